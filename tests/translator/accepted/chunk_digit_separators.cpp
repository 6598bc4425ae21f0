// chunk(1'000) is a C++14 integer literal like any other (it was refused as not decimal).
#include <vector>

#pragma mssp state
struct S {
  std::vector<double> v;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for fill chunk(1'000)
  for (int i = 0; i < 4000; ++i) {
    s.v[i] = 1;
  }
}

int main() {}
