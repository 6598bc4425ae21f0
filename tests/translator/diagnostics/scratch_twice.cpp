#include <vector>

#pragma mssp state
struct S {
  std::vector<double> rows;
  std::vector<double> lines;
};

#pragma mssp program scratch(rows) scratch(lines)
void run(S& s) {
#pragma mssp parallel_for fill
  for (int i = 0; i < 8; ++i) s.rows[i] = s.lines[i] = i;
}

int main() {
  S s;
  s.rows.resize(8);
  s.lines.resize(8);
  run(s);
}

// CHECK: {{.*}}scratch_twice.cpp:9:36: error: clause 'scratch' appears twice; merge its lists
