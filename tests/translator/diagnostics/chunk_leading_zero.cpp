#include <vector>

#pragma mssp state
struct S {
  std::vector<double> v;
};

// chunk(010) was read as ten iterations, where C++ reads 010 as eight.
#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for fill chunk(010)
  for (int i = 0; i < 16; ++i) {
    s.v[i] = 1;
  }
}

int main() {}

// CHECK: {{.*}}chunk_leading_zero.cpp:11:38: error: chunk(010): C++ reads a number with a leading 0 as octal; write the number of iterations in decimal, without it
