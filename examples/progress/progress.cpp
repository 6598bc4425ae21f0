// A program that reports its progress from inside its blocks, as people write first: a line
// per pass from a block, a line every so many items from a parallel_for, a warning on stderr.
// The cluster run must print exactly these lines in this order: blocks print on the slaves,
// the master prints what each printed when it commits, and a pass speculated past the end of
// the loop prints nothing.
//   progress [ITEMS] [PASSES]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

#pragma mssp state
struct Work {
  int items = 0;
  int passes = 0;
  std::vector<double> x;
  double total = 0;
  int pass = 0;
};

#pragma mssp program
void process(Work& s) {
  while (s.pass < s.passes) {
#pragma mssp parallel_for refine reduce(+: total)
    for (int i = 0; i < s.items; ++i) {
      s.x[i] = std::sqrt(s.x[i] + 1.0 + s.pass);
      s.total += s.x[i];
      if (i % 5000 == 0) std::printf("  pass %d: item %d is %.6f\n", s.pass, i, s.x[i]);
      if (i == s.items - 1 && s.pass == 1) std::fprintf(stderr, "warning: pass %d reached the last item\n", s.pass);
    }
#pragma mssp block report
    {
      std::cout << "pass " << s.pass << " done, total about " << std::lround(s.total) << std::endl;
      s.pass += 1;
    }
  }
}

int main(int argc, char** argv) {
  Work s;
  s.items = argc > 1 ? std::atoi(argv[1]) : 20000;
  s.passes = argc > 2 ? std::atoi(argv[2]) : 4;
  if (s.items < 1 || s.passes < 1) {
    std::fprintf(stderr, "progress: need ITEMS >= 1 and PASSES >= 1\n");
    return 2;
  }
  s.x.assign(s.items, 0.0);
  process(s);
  std::printf("reduced total %a\n", s.total);
  return 0;
}
