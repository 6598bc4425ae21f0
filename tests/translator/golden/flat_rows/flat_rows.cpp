// Flat 2-D arrays, f[i * n + j] with 0 <= j < n in an inner loop, are partitioned by rows of the
// outer index: row lengths from a local of the program function, a state field (through a
// helper given the state and the row) and a constant; halos a row away; whole rows written
// (a write only, unless a 'continue' may skip it).
#include <vector>

constexpr int kWidth = 8;

#pragma mssp state
struct Grid {
  int n = 0;
  std::vector<double> a, b, c, fixed;
  double total = 0;
};

static void scale_row(Grid& s, int i) {
  for (int j = 0; j < s.n; ++j) s.c[i * s.n + j] *= 2;
}

#pragma mssp program
void run(Grid& s) {
  const int n = s.n;
  // Every element of row i assigned: a write only, rows of n.
#pragma mssp parallel_for fill
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) s.a[i * n + j] = i + 0.5 * j;
  // The rows above and below: a halo of one row and one element.
#pragma mssp parallel_for smooth reduce(+: total)
  for (int i = 1; i < n - 1; ++i)
    for (int j = 1; j < n - 1; ++j) {
      int k = i * n + j;
      s.b[k] = s.a[k - n] + s.a[k + n] + s.a[(i - 1) * n + j - 1];
      s.total += s.b[k];
    }
  // A row skipped by 'continue' keeps its values: the write reads the rows too.
#pragma mssp parallel_for clear_even
  for (int i = 0; i < n; ++i) {
    if (i % 2) continue;
    for (int j = 0; j < n; ++j) s.b[i * n + j] = 0;
  }
#pragma mssp parallel_for twice
  for (int i = 0; i < s.n; ++i) scale_row(s, i);
#pragma mssp parallel_for constant_rows chunk(2)
  for (int i = 0; i < kWidth; ++i)
    for (int j = 0; j <= kWidth - 1; ++j) s.fixed[i * kWidth + j] += 1.0;
}

int main() {
  Grid s;
  s.n = 6;
  s.a.assign(36, 0.0);
  s.b = s.a;
  s.c.assign(36, 1.0);
  s.fixed.assign(kWidth * kWidth, 0.0);
  run(s);
  return s.c[35] == 2.0 && s.fixed[63] == 1.0 ? 0 : 1;
}
