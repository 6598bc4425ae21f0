// main sets a global before the program function and a block reads it: the slaves hold the
// value it was initialised with.
#include <cstdlib>
#include <vector>

#pragma mssp state
struct S {
  int n = 8;
  std::vector<double> v;
};

double scale = 1.0;

double scaled(int i) { return scale * i; }

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for fill
  for (int i = 0; i < s.n; ++i) {
    s.v[i] = scaled(i);
  }
}

int main(int argc, char** argv) {
  S s;
  s.v.resize(s.n);
  if (argc > 1) scale = std::atof(argv[1]);
  run(s);
}

// CHECK: {{.*}}hidden_global_set_by_main.cpp:14:31: error: parallel_for 'fill' reads global variable 'scale', which 'main' writes; every node has its own copy of it, so a slave holds the value it was initialised with, not the one the master gave it: put it in the state (a field of 'S'), or make it const if it never changes
// CHECK: {{.*}}hidden_global_set_by_main.cpp:20:14: note: reached from this call
// CHECK: {{.*}}hidden_global_set_by_main.cpp:27:17: note: written here
// CHECK-NOT: error:
