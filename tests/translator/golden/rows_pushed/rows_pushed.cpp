// Rows of different lengths: each iteration pushes its own row, a later loop reads it.
#include <cstdio>
#include <vector>

#pragma mssp state
struct Lines {
  int count = 0;
  std::vector<std::vector<int>> hits;
  std::vector<long> sums;
};

#pragma mssp program
void trace(Lines& s) {
#pragma mssp parallel_for cast chunk(8)
  for (int i = 0; i < s.count; ++i) {
    s.hits[i].clear();
    for (int k = 0; k < i % 5; ++k) s.hits[i].push_back(i * k);
  }
#pragma mssp parallel_for total chunk(8)
  for (int i = 0; i < s.count; ++i) {
    long sum = 0;
    for (int hit : s.hits[i]) sum += hit;
    s.sums[i] = sum;
  }
}

int main() {
  Lines s;
  s.count = 40;
  s.hits.resize(40);
  s.sums.resize(40);
  trace(s);
  std::printf("%ld\n", s.sums[39]);
}
