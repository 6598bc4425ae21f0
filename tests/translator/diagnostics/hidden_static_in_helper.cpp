// A helper two calls below the block numbers its calls with a function-local static.
#include <vector>

#pragma mssp state
struct S {
  int n = 4;
  std::vector<long> ids;
};

long next_id() {
  static long last = 0;
  return ++last;
}

long labelled(long base) { return base * 1000 + next_id(); }

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for label
  for (int i = 0; i < s.n; ++i) {
    s.ids[i] = labelled(i);
  }
}

int main() {
  S s;
  s.ids.resize(s.n);
  run(s);
}

// CHECK: {{.*}}hidden_static_in_helper.cpp:11:15: error: parallel_for 'label' reaches 'next_id', which keeps function-local static 'last'; a static lives on every node separately and keeps its value from one instance to the next, so the slave that runs an instance holds another value than the sequential run would: put it in the state (a field of 'S')
// CHECK: {{.*}}hidden_static_in_helper.cpp:15:49: note: reached from this call
// CHECK: {{.*}}hidden_static_in_helper.cpp:21:16: note: reached from this call
// CHECK-NOT: error:
