#include <vector>

#pragma mssp state
struct S {
  std::vector<double> v;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for fill chunk(0)
  for (int i = 0; i < 16; ++i) {
    s.v[i] = 1;
  }
}

int main() {}

// CHECK: {{.*}}bad_chunk.cpp:10:38: error: chunk(0) is not a positive decimal integer; write the number of iterations per block instance, e.g. chunk(64)
