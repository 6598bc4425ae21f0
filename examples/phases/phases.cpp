// A population through the phases of an outbreak, written as one would first write it: a
// switch on the phase in the program function (the master runs it like an if/else chain,
// falling through as C++ does), range-for loops over the state inside blocks (ordinary loops
// there), and a daily report printed from a block.
//   phases [CELLS] [DAYS]
#include <cstdio>
#include <cstdlib>
#include <vector>

enum Phase { kGrowth, kPlateau, kDecline, kOver };

#pragma mssp state
struct Outbreak {
  std::vector<double> cases;  // per district
  int phase = kGrowth;
  int day = 0;
  int days = 0;
  double total = 0;
};

#pragma mssp program
void simulate(Outbreak& s) {
  const int districts = static_cast<int>(s.cases.size());
  while (s.day < s.days && s.phase != kOver) {
    switch (s.phase) {
      case kGrowth:
#pragma mssp parallel_for grow
        for (int i = 0; i < districts; ++i) s.cases[i] *= 1.0 + 0.02 * (i % 5);
        break;
      case kPlateau:
#pragma mssp block plateau
        for (double& c : s.cases) c = 0.5 * (c + 40.0);
        [[fallthrough]];  // a plateau also declines a little
      case kDecline:
#pragma mssp parallel_for decline
        for (int i = 0; i < districts; ++i) s.cases[i] *= 0.9;
        break;
      default:
        break;
    }
#pragma mssp block census
    {
      double total = 0;
      for (double c : s.cases) total += c;
      switch (s.phase) {
        case kGrowth: if (total > 50.0 * s.cases.size()) s.phase = kPlateau; break;
        case kPlateau: s.phase = kDecline; break;
        case kDecline: if (total < 5.0 * s.cases.size()) s.phase = kOver; break;
      }
      s.total = total;
      s.day += 1;
      std::printf("day %d phase %d cases %.17g\n", s.day, s.phase, total);
    }
  }
}

int main(int argc, char** argv) {
  Outbreak s;
  const int districts = argc > 1 ? std::atoi(argv[1]) : 1000;
  s.days = argc > 2 ? std::atoi(argv[2]) : 100;
  if (districts < 1 || s.days < 1) {
    std::fprintf(stderr, "phases: need CELLS >= 1 and DAYS >= 1\n");
    return 2;
  }
  s.cases.assign(districts, 0.0);
  for (int i = 0; i < districts; ++i) s.cases[i] = 1.0 + (i % 13);
  simulate(s);
  std::printf("days %d phase %d total %a\n", s.day, s.phase, s.total);
  return 0;
}
