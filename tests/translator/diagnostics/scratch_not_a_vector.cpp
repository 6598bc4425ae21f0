#include <array>

#pragma mssp state
struct S {
  std::array<double, 8> rows;
};

#pragma mssp program scratch(rows)
void run(S& s) {
#pragma mssp block fill
  { s.rows[0] = 1; }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}scratch_not_a_vector.cpp:8:30: error: scratch field 'rows' must be a std::vector whose elements or rows a parallel_for writes; it has type std::array<double, 8>, which moves as one value and so cannot stay spread over the slaves: remove it from scratch()
