// A per-node cache derived from state: a prefix-sum table, rebuilt only when weights change.
#include <cstdio>
#include <vector>

#pragma mssp state
struct Weights {
  std::vector<double> weights;
  std::vector<double> queries;
  std::vector<double> answers;
};

struct PrefixTable {
  std::vector<double> prefix;
};

// Builds the table from the weights; msspc makes each node call it once per version of them.
#pragma mssp cached(weights)
const PrefixTable& prefix_table(const Weights& s) {
  static PrefixTable table;
  table.prefix.assign(1, 0.0);
  for (double w : s.weights) table.prefix.push_back(table.prefix.back() + w);
  return table;
}

#pragma mssp program
void answer(Weights& s) {
#pragma mssp parallel_for lookup chunk(4)
  for (int i = 0; i < static_cast<int>(s.queries.size()); ++i) {
    const PrefixTable& table = prefix_table(s);
    s.answers[i] = table.prefix[static_cast<std::size_t>(s.queries[i])];
  }
}

int main() {
  Weights s;
  s.weights.assign(10, 1.5);
  s.queries = {1, 2, 3, 4, 5, 6, 7, 8};
  s.answers.resize(8);
  answer(s);
  std::printf("%g\n", s.answers[7]);
}
