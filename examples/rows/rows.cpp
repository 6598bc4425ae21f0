// Rows that stay where they were made, the shape of the radiosity solver's stored lines: one
// parallel_for builds a row per item into a scratch field, later passes read each row where
// it was built and only their sums travel.
//   rows [ITEMS] [PASSES] [rewrite]
// `rewrite` builds the rows a second time: the runtime must first fetch the kept rows back to
// the master (their only copy would be lost if the rewrite were squashed).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#pragma mssp state
struct Rows {
  int items = 0;
  int passes = 0;
  int rewrite = 0;
  std::vector<std::vector<long>> rows;  // row i: the values of item i (scratch)
  long stored = 0;                      // values in all rows
  long total = 0;                       // sum over the passes
  int pass = 0;
};

static std::vector<long> valuesOf(int item) {
  std::vector<long> row(static_cast<std::size_t>(item % 7 + 1));
  for (std::size_t k = 0; k < row.size(); ++k) row[k] = 3 * item + static_cast<long>(k);
  return row;
}

#pragma mssp program scratch(rows)
void sumRows(Rows& s) {
#pragma mssp parallel_for build chunk(2) reduce(+: stored)
  for (int i = 0; i < s.items; ++i) {
    s.rows[i] = valuesOf(i);
    s.stored += static_cast<long>(s.rows[i].size());
  }
  if (s.rewrite) {
#pragma mssp parallel_for rebuild chunk(2)
    for (int i = 0; i < s.items; ++i) s.rows[i] = valuesOf(i + 1);
  }
  while (s.pass < s.passes) {
#pragma mssp parallel_for weigh chunk(2) reduce(+: total)
    for (int i = 0; i < s.items; ++i) {
      for (long v : s.rows[i]) s.total += v * (s.pass + 1);
    }
#pragma mssp block next_pass
    s.pass += 1;
  }
}

int main(int argc, char** argv) {
  Rows s;
  s.items = argc > 1 ? std::atoi(argv[1]) : 40;
  s.passes = argc > 2 ? std::atoi(argv[2]) : 3;
  s.rewrite = argc > 3 && std::strcmp(argv[3], "rewrite") == 0;
  if (s.items < 1 || s.passes < 0) {
    std::fprintf(stderr, "rows: need at least one item and 0 or more passes\n");
    return 2;
  }
  s.rows.resize(static_cast<std::size_t>(s.items));
  sumRows(s);
  std::printf("passes %d\n", s.pass);
  std::printf("stored %ld\n", s.stored);
  std::printf("total %ld\n", s.total);
  return 0;
}
