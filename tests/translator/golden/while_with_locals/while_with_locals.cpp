// A while loop over a local the master updates, an if/else on a local, and a block that
// reads a local computed from state (the master waits for the state's committed value).
#include <cstdio>

#pragma mssp state
struct Budget {
  double balance = 100;
  double rate = 0.05;
  int years = 0;
};

#pragma mssp program
void grow(Budget& s) {
  int year = 0;
  const double target = s.balance * 2;
  while (year < 30) {
    if (year % 10 == 0) {
#pragma mssp block bonus
      { s.balance += 10; }
    } else {
#pragma mssp block interest
      {
        s.balance *= 1 + s.rate;
        if (s.balance > target) s.years = year;
      }
    }
    year += 1;
  }
}

int main() {
  Budget s;
  grow(s);
  std::printf("%.6f %d\n", s.balance, s.years);
}
