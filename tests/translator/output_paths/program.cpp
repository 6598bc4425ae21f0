// A small program for tests/translator/output_paths.sh: msspc's inputs and outputs.
#include <cstdio>

#include "state.h"

#pragma mssp program
void run(Field& s) {
#pragma mssp parallel_for fill reduce(+: total)
  for (int i = 0; i < 64; ++i) {
    s.v[i] = i;
    s.total += i;
  }
}

int main() {
  Field s;
  run(s);
  std::printf("%g\n", s.total);
}
