// Reads at loop-invariant offsets from the induction variable are partitioned reads with a
// halo the master computes at issue: through a helper given the vector and the index, with
// the offset from the state, from a local, or from a sum; a const copy of the induction
// variable is the induction variable; a helper given the state and the index writes its
// element. An index that varies with the iteration stays a whole read.
#include <vector>

#pragma mssp state
struct Field {
  int n = 0;
  std::vector<double> u, v, w, out;
  std::vector<int> index;
};

static double north_south(const std::vector<double>& f, int width, int k) {
  return f[k - width] + f[k + width];
}

static void update_cell(Field& s, int k) { s.out[k] = 2.0 * s.w[k + 1]; }

#pragma mssp program
void sweep(Field& s) {
  const int width = s.n;
  const int cells = s.n * s.n;
#pragma mssp parallel_for helper
  for (int k = width; k < cells - width; ++k) s.v[k] = north_south(s.u, width, k);
#pragma mssp parallel_for from_state
  for (int k = s.n; k < cells - s.n; ++k) {
    const int here = k;
    s.w[here] = s.v[here - s.n] + s.v[k + 2 * s.n - 1] + s.v[k + 1];
  }
#pragma mssp parallel_for cells
  for (int k = 0; k < cells - 1; ++k) update_cell(s, k);
#pragma mssp parallel_for gather
  for (int k = 0; k < cells; ++k) s.v[k] = s.u[s.index[k]];
}

int main() {
  Field s;
  s.n = 4;
  s.u.assign(16, 1.0);
  s.v = s.w = s.out = s.u;
  s.index.assign(16, 0);
  sweep(s);
  return 0;
}
