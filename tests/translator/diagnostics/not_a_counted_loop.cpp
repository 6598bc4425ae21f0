#include <vector>

#pragma mssp state
struct S {
  std::vector<double> v;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for halves
  for (int i = 0; i < 16; i += 2) {
    s.v[i] = 1;
  }
}

int main() {}

// CHECK: {{.*}}not_a_counted_loop.cpp:11:3: error: parallel_for 'halves' must be a counted loop 'for (int i = A; i < B; ++i)' (or 'i <= B', 'i++', 'i += 1'), so that its iterations can be cut into chunks
