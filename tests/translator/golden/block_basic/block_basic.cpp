// One block that reads and writes whole fields.
#include <cstdio>

#pragma mssp state
struct Counter {
  long start = 0;
  long value = 0;
};

#pragma mssp program
void count(Counter& s) {
#pragma mssp block add
  {
    // the whole work of the program: one instance
    s.value = s.start + 42;
  }
}

int main() {
  Counter s;
  s.start = 8;
  count(s);
  std::printf("%ld\n", s.value);
  return 0;
}
