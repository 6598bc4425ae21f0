// The other kinds of hidden state, one error each: a static data member, a namespace-scope
// variable, a global random engine, std::random_device, the date, strtok's position, the
// locale, and memory written through a global pointer by a library call.
#include <chrono>
#include <clocale>
#include <cstring>
#include <ctime>
#include <random>

#pragma mssp state
struct S {
  double x = 0;
  char text[16] = "a b c";
};

struct Tally {
  static long total;
};
long Tally::total = 0;

namespace progress {
int steps = 0;
}

std::mt19937 shared_engine(42);
char* line_buffer = nullptr;

void count_step() { progress::steps += 1; }

#pragma mssp program
void run(S& s) {
#pragma mssp block step
  {
    Tally::total += 1;
    count_step();
    s.x += shared_engine() % 7;
    std::random_device entropy;
    s.x += std::time(nullptr) % 2;
    s.x += std::chrono::system_clock::now().time_since_epoch().count() % 2;
    s.x += std::strtok(s.text, " ") != nullptr;
    std::setlocale(LC_ALL, "C");
    std::memset(line_buffer, 0, 4);
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}hidden_library_state.cpp:34:5: error: block 'step' writes static data member 'Tally::total'; {{.*}}: put it in the state (a field of 'S')
// CHECK: {{.*}}hidden_library_state.cpp:28:21: error: block 'step' writes namespace-scope variable 'progress::steps'; {{.*}}: put it in the state (a field of 'S')
// CHECK: {{.*}}hidden_library_state.cpp:35:5: note: reached from this call
// CHECK: {{.*}}hidden_library_state.cpp:36:12: error: block 'step' draws from global variable 'shared_engine', a random engine; every node has its own copy of it, so each slave draws its own sequence: use a counter-based generator keyed by the iteration, e.g. Random123
// CHECK: {{.*}}hidden_library_state.cpp:37:24: error: block 'step' constructs std::random_device, which reads the node's own entropy source: use a counter-based generator keyed by the iteration
// CHECK: {{.*}}hidden_library_state.cpp:38:12: error: block 'step' calls 'time', which reads the date or the CPU time: both differ on every node and in every run: put the time in the state before the program function if the results need it; to time a block, use std::chrono::steady_clock
// CHECK: {{.*}}hidden_library_state.cpp:39:12: error: block 'step' calls 'std::chrono::system_clock::now', which reads the date
// CHECK: {{.*}}hidden_library_state.cpp:40:12: error: block 'step' calls 'strtok', which keeps a position or a result buffer between calls{{.*}}: use the form that takes the position or buffer as an argument (strtok_r
// CHECK: {{.*}}hidden_library_state.cpp:41:5: error: block 'step' calls 'setlocale', which reads or changes a setting of the process, one that every node holds for itself
// CHECK: {{.*}}hidden_library_state.cpp:42:17: error: block 'step' passes global variable 'line_buffer', a pointer, to 'memset', which may write through it; {{.*}}put the data in the state
// CHECK-NOT: error:
