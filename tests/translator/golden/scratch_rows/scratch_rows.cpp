// scratch(): each round a parallel_for pushes rows of `hits` and a second one reads its own
// rows; the rows stay on the slave that made them. After the program function `hits` is on
// the master as it was when the function started; `sums` and `rounds` come back as usual.
#include <cstdio>
#include <vector>

#pragma mssp state
struct Lines {
  int count = 0;
  int rounds = 0;
  std::vector<std::vector<int>> hits;
  std::vector<long> sums;
};

#pragma mssp program scratch(hits)
void trace(Lines& s) {
  for (int round = 0; round < 3; ++round) {
#pragma mssp parallel_for cast chunk(8)
    for (int i = 0; i < s.count; ++i) {
      s.hits[i].clear();
      for (int k = 0; k < (i + round) % 5; ++k) s.hits[i].push_back(i * k);
    }
#pragma mssp parallel_for total chunk(8)
    for (int i = 0; i < s.count; ++i) {
      long sum = 0;
      for (int hit : s.hits[i]) sum += hit;
      s.sums[i] += sum;
    }
#pragma mssp block count
    { s.rounds += 1; }
  }
}

int main() {
  Lines s;
  s.count = 40;
  s.hits.resize(40);
  s.sums.resize(40);
  trace(s);
  std::printf("%ld %d %zu\n", s.sums[39], s.rounds, s.hits[39].size());
}
