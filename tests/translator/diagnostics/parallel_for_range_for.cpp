// A parallel_for must be a counted loop: on a range-for the error says how to count.
#include <vector>

#pragma mssp state
struct S {
  std::vector<double> v;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for twice
  for (double& x : s.v) x *= 2;
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}parallel_for_range_for.cpp:12:3: error: '#pragma mssp parallel_for' must annotate a for loop 'for (int i = A; i < B; ++i)' of the program function, not a range-based for loop: count an index, 'for (std::size_t i = 0; i < s.v.size(); ++i)', and use s.v[i] in the body
