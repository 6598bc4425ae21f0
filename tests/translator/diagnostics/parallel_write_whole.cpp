// A parallel_for may write f[i] or reduce(+) fields only.
#include <vector>

#pragma mssp state
struct S {
  int n = 8;
  std::vector<double> v;
  double last = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for fill chunk(2)
  for (int i = 0; i < s.n; ++i) {
    s.v[i] = i;
    s.last = s.v[i];
  }
}

int main() {
  S s;
  s.v.resize(8);
  run(s);
}

// CHECK: {{.*}}parallel_write_whole.cpp:16:7: error: parallel_for 'fill' writes state field 'last' as a whole; iterations run at once on different nodes, so a write must go to last[i] (or a member or row of it), or the field must be listed in reduce(+: last)
