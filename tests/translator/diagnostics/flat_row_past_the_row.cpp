// A flat 2-D write f[i * n + j] is a row of the outer index only when the inner loop keeps
// 0 <= j < n: 'j <= n' reaches the next row, and the error says so.
#include <vector>

#pragma mssp state
struct S {
  int n = 4;
  std::vector<double> grid;
};

#pragma mssp program
void run(S& s) {
  const int n = s.n;
#pragma mssp parallel_for clear
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= n; ++j) s.grid[i * n + j] = 0;
}

int main() {
  S s;
  s.grid.assign(s.n * s.n + 1, 1.0);
  run(s);
}

// CHECK: {{.*}}flat_row_past_the_row.cpp:16:34: error: parallel_for 'clear' writes state field 'grid' at an index that is not its induction variable 'i' (the loop over 'j' must end at the row length 'n' (or before it: 'j < n - 1'), written the same way, so that the row of i is its elements [i * n, i * n + n)); iterations run at once on different nodes, so a write must go to grid[i] (or a member or row of it, or row i of a flat array, grid[i * n + j] in a loop keeping 0 <= j < n), or the field must be listed in reduce(+: grid)
