// A parallel_for written with '!=' is not a counted loop: the error points at the '!='.
#include <vector>

#pragma mssp state
struct S {
  int n = 4;
  std::vector<double> v;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for twice
  for (int i = 0; i != s.n; ++i) s.v[i] *= 2;
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}loop_not_equal.cpp:13:21: error: parallel_for 'twice' must be a counted loop 'for (int i = A; i < B; ++i)' (or 'i <= B', 'i++', 'i += 1'), so that its iterations can be cut into chunks; its condition uses '!=': write 'i < B'
