// Nested control loops in the program body around a block that reads both induction variables.
#include <cstdio>
#include <vector>

#pragma mssp state
struct Table {
  int rows = 0;
  int columns = 0;
  std::vector<long> cells;
};

#pragma mssp program
void fill(Table& s) {
  for (int r = 0; r < s.rows; ++r) {
    for (int c = 0; c < s.columns; ++c) {
#pragma mssp block put
      s.cells[r * s.columns + c] = 10L * r + c;
    }
  }
}

int main() {
  Table s;
  s.rows = 3;
  s.columns = 4;
  s.cells.resize(12);
  fill(s);
  std::printf("%ld\n", s.cells[11]);
}
