// A write of the whole field through a function that takes it by reference.
#include <vector>

#pragma mssp state
struct S {
  int n = 8;
  std::vector<double> v;
};

void clear_all(std::vector<double>& values);

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for clear
  for (int i = 0; i < s.n; ++i) {
    clear_all(s.v);
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}parallel_write_through_call.cpp:16:17: error: parallel_for 'clear' writes state field 'v' as a whole; iterations run at once on different nodes, so a write must go to v[i] (or a member or row of it), or the field must be listed in reduce(+: v)
