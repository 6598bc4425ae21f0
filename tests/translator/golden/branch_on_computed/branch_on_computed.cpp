// Branches on values being computed: an if on a field a block writes, and a do-while.
#include <cstdio>

#pragma mssp state
struct Collatz {
  long value = 27;
  long steps = 0;
  long peak = 0;
};

#pragma mssp program
void collatz(Collatz& s) {
  do {
    if (s.value % 2 == 0) {
#pragma mssp block halve
      { s.value /= 2; }
    } else {
#pragma mssp block triple speculate(value: last)
      { s.value = 3 * s.value + 1; }
    }
#pragma mssp block count
    {
      s.steps += 1;
      if (s.value > s.peak) s.peak = s.value;
    }
  } while (s.value != 1);
}

int main() {
  Collatz s;
  collatz(s);
  std::printf("%ld %ld\n", s.steps, s.peak);
}
