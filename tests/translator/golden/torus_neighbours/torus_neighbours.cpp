// Neighbours on a torus over a flat index k (i = k / n, j = k % n): each wrapped coordinate
// adds two offsets the master computes at issue, so the far side's row is read, not the whole
// grid. `a` is read through locals, `b` inline with the product turned round and a shift read
// from the state; `c` at a stride the analysis cannot bound, so it is read whole. In `taller`
// the loop runs past n * n, where rows wrap by other offsets: `a` is read whole there.
#include <vector>

#pragma mssp state
struct Grid {
  int n = 0;
  int shift = 2;
  std::vector<double> a, b, c, out, tall;
};

#pragma mssp program
void smooth(Grid& s) {
  const int n = s.n;
#pragma mssp parallel_for average
  for (int k = 0; k < n * n; ++k) {
    const int i = k / n, j = k % n;
    const int up = (i + n - 1) % n;
    const int right = (j + 1) % n;
    s.out[k] = s.a[up * n + j] + s.a[i * n + right] + s.b[n * ((k / n + s.shift) % n) + (k % n + n - 1) % n] +
               s.c[((i * 2) % n) * n + j];
  }
#pragma mssp parallel_for taller
  for (int k = 0; k < 2 * n * n; ++k) s.tall[k] = s.a[((k / n + 1) % n) * n + k % n];
}

int main() {
  Grid s;
  s.n = 8;
  s.a.assign(64, 1.0);
  s.b = s.c = s.out = s.a;
  s.tall.assign(128, 0.0);
  smooth(s);
  return s.out[0] == 4.0 ? 0 : 1;
}
