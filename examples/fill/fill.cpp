// A table allocated in one block and filled by the parallel_for after it, the way people write
// it first: the loop's chunks are issued while the allocation is still in flight, so they must
// wait for the table's new length (they were once sized by the old one: writes lost, or a
// slave out of bounds). Each round the table grows, and a reduce(+) histogram is resized too.
//   fill [SIZE] [ROUNDS]
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Table {
  int size = 0;
  int rounds = 0;
  std::vector<double> squares;
  std::vector<double> histogram;  // the squares' sum by residue, resized each round
  double total = 0;
};

#pragma mssp program
void tabulate(Table& s) {
  const int size = s.size;
  const int rounds = s.rounds;
  for (int round = 0; round < rounds; ++round) {
    const int n = size + 37 * round;
    const int bins = 3 + round;
#pragma mssp block allocate
    {
      s.squares.assign(n, 0.0);
      s.histogram.assign(bins, 0.0);
    }
#pragma mssp parallel_for fill
    for (int i = 0; i < n; ++i) {
      s.squares[i] = static_cast<double>(i) * i + round;
    }
#pragma mssp parallel_for bin reduce(+: histogram, total)
    for (int i = 0; i < n; ++i) {
      s.histogram[i % bins] += s.squares[i];
      s.total += 1e-3 * s.squares[i];
    }
  }
}

int main(int argc, char** argv) {
  const int size = argc > 1 ? std::atoi(argv[1]) : 5000;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 4;
  if (size < 1 || rounds < 1) {
    std::fprintf(stderr, "fill: need SIZE >= 1 and ROUNDS >= 1, got %d and %d\n", size, rounds);
    return 2;
  }
  Table s;
  s.size = size;
  s.rounds = rounds;
  tabulate(s);
  std::printf("squares %zu first %.17g last %.17g\n", s.squares.size(), s.squares.front(), s.squares.back());
  for (std::size_t b = 0; b < s.histogram.size(); ++b) std::printf("reduced histogram[%zu] %a\n", b, s.histogram[b]);
  std::printf("reduced total %a\n", s.total);
  return 0;
}
