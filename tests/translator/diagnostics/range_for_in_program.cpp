// A range-for in the program function itself (not in a block) is refused, with both fixes.
#include <vector>

#pragma mssp state
struct S {
  std::vector<double> v;
  double total = 0;
};

#pragma mssp program
void run(S& s) {
  for (double& x : s.v) {
#pragma mssp block add
    s.total += 1;
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}range_for_in_program.cpp:12:3: error: a range-for in the program function, outside any block; the master keeps the program function's locals as values it can checkpoint, and a range-for's variable and iterators point into the container: put the whole loop in a '#pragma mssp block' (inside a block it is an ordinary loop), or, to issue blocks from it, count an index: 'for (std::size_t k = 0; k < s.v.size(); ++k)'
