#include <vector>

#pragma mssp state
struct S {
  std::vector<double> rows;
};

#pragma mssp program scratch(rows, lines)
void run(S& s) {
#pragma mssp parallel_for fill
  for (int i = 0; i < 8; ++i) s.rows[i] = i;
}

int main() {
  S s;
  s.rows.resize(8);
  run(s);
}

// CHECK: {{.*}}scratch_not_a_field.cpp:8:36: error: scratch() names 'lines', which is not a field of the state struct 'S'; name a std::vector field of the state that the program's blocks write row by row
