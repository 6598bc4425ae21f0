#include <vector>

#pragma mssp state
struct S {
  std::vector<std::vector<int>> rows;
};

#pragma mssp program scratch(rows)
void run(S& s) {
#pragma mssp block reset
  { s.rows.assign(8, {}); }
#pragma mssp parallel_for fill
  for (int i = 0; i < 8; ++i) s.rows[i].push_back(i);
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}scratch_written_whole.cpp:11:7: error: block 'reset' writes scratch field 'rows' as a whole; the rows of a scratch field stay on the slaves that wrote them, and a whole write would have to come back to the master: write rows[i] in a parallel_for over its rows, or remove 'rows' from the program's scratch()
