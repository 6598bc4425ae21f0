// Writing f[i + 1] from iteration i races with the chunk that owns i + 1.
#include <vector>

#pragma mssp state
struct S {
  int n = 8;
  std::vector<double> v;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for shift
  for (int i = 0; i < s.n - 1; ++i) {
    s.v[i + 1] = 2.0 * i;
  }
}

int main() {
  S s;
  s.v.resize(8);
  run(s);
}

// CHECK: {{.*}}parallel_write_neighbour.cpp:14:5: error: parallel_for 'shift' writes state field 'v' at an element other than [i]; iterations run at once on different nodes, so a write must go to v[i] (or a member or row of it), or the field must be listed in reduce(+: v)
