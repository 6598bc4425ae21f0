// break, continue and return in the program function's control flow.
#include <cstdio>

#pragma mssp state
struct Search {
  long value = 1;
  long limit = 1000;
  int rounds = 0;
};

#pragma mssp program
void search(Search& s) {
  for (int round = 0;; ++round) {
    if (round % 2 == 1) continue;
#pragma mssp block grow
    {
      s.value *= 3;
      s.rounds += 1;
    }
    if (s.value > s.limit) break;
    if (round > 100) return;
  }
#pragma mssp block finish
  { s.value -= s.limit; }
}

int main() {
  Search s;
  search(s);
  std::printf("%ld %d\n", s.value, s.rounds);
}
