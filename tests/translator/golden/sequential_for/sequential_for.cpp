// sequential_for in both forms: a for loop whose iterations depend on each other, and a while.
#include <cstdio>

#pragma mssp state
struct Series {
  double value = 1.0;
  int steps = 0;
};

#pragma mssp program
void iterate(Series& s) {
  const int rounds = 10;
#pragma mssp sequential_for newton
  for (int k = 0; k < rounds; ++k) {
    if (k % 4 == 3) continue;  // ends this iteration: the slave runs the body in a do-while
    s.value = 0.5 * (s.value + 2.0 / s.value);
  }
#pragma mssp sequential_for halve
  while (s.value > 0.01) {
    s.value /= 2;
    s.steps += 1;
  }
}

int main() {
  Series s;
  iterate(s);
  std::printf("%.17g %d\n", s.value, s.steps);
}
