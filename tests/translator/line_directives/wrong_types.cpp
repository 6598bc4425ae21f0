// Errors in the user's code of a translated program are reported at the annotated file's lines
// (the #line directives msspc writes). msspc parses this file without MSSP_WRONG_TYPES; the
// test compiles the master and the slave with it, so a block body, a parallel_for body and a
// loop condition of the program function each hold a type error.
#include <vector>

#ifdef MSSP_WRONG_TYPES
#define LIMIT "ten"
#else
#define LIMIT 10
#endif

#pragma mssp state
struct Totals {
  long rounds = 0;
  std::vector<double> cells = std::vector<double>(8);
};

#pragma mssp program
void run(Totals& s) {
  while (s.rounds < LIMIT) {
#pragma mssp block next_round
    {
#ifdef MSSP_WRONG_TYPES
      long wrong = s.cells;
#endif
      s.rounds += 1;
    }
#pragma mssp parallel_for scale
    for (int i = 0; i < 8; ++i) {
#ifdef MSSP_WRONG_TYPES
      s.cells[i] = s.cells;
#endif
      s.cells[i] *= 0.5;
    }
  }
}

int main() {
  Totals s;
  run(s);
  return s.rounds == 10 ? 0 : 1;
}

// Both programs: the block bodies are in the tables header they include.
// BODIES: wrong_types.cpp:25:20: error: cannot convert {{.*}}std::vector<double>{{.*}} to {{.*}}long
// BODIES: wrong_types.cpp:32:20: error: cannot convert {{.*}}std::vector<double>{{.*}} to
// The master alone evaluates the program function's conditions.
// CONDITION: wrong_types.cpp:21:19: error: ISO C++ forbids comparison between pointer and integer
