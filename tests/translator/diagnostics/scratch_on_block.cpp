#include <vector>

#pragma mssp state
struct S {
  std::vector<double> rows;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for fill scratch(rows)
  for (int i = 0; i < 8; ++i) s.rows[i] = i;
}

int main() {
  S s;
  s.rows.resize(8);
  run(s);
}

// CHECK: {{.*}}scratch_on_block.cpp:10:32: error: clause 'scratch' is not allowed on 'parallel_for'; a parallel_for takes chunk(N), reduce(+|max|min: FIELD, ...) and speculate(FIELD: PREDICTOR, ...); scratch(FIELD, ...) is a clause of '#pragma mssp program'
