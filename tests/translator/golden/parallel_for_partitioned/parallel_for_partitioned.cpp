// A stencil: reads cells[i - 1 .. i + 1], writes out[i]; chunks of 32 iterations.
#include <cstdio>
#include <vector>

#pragma mssp state
struct Grid {
  std::vector<double> cells;
  std::vector<double> out;
};

#pragma mssp program
void smooth(Grid& s) {
  const int n = static_cast<int>(s.cells.size());
#pragma mssp parallel_for average chunk(32)
  for (int i = 1; i < n - 1; ++i) {
    s.out[i] = (s.cells[i - 1] + s.cells[i] + s.cells[i + 1]) / 3.0;
  }
}

int main() {
  Grid s;
  s.cells.assign(100, 1.0);
  s.out.assign(100, 0.0);
  smooth(s);
  std::printf("%f\n", s.out[50]);
}
