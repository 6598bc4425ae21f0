#include <vector>

#pragma mssp state
struct S {
  std::vector<std::vector<int>> rows;
  std::vector<long> sums;
};

#pragma mssp program scratch(rows)
void run(S& s) {
#pragma mssp parallel_for sum
  for (int i = 0; i < static_cast<int>(s.rows.size()); ++i)
    for (int x : s.rows[i]) s.sums[i] += x;
}

int main() {
  S s;
  s.rows.resize(8);
  s.sums.resize(8);
  run(s);
}

// CHECK: {{.*}}scratch_read_by_bound.cpp:12:42: error: the program function's control flow reads scratch field 'rows'; its rows stay on the slaves that wrote them and the master does not hold them
