// A block writes through a pointer kept in a global: the memory is the slave's own.
#include <vector>

#pragma mssp state
struct S {
  int n = 8;
  std::vector<double> v;
};

double* scratch_buffer = nullptr;

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for fill
  for (int i = 0; i < s.n; ++i) {
    s.v[i] = i;
    scratch_buffer[i] = 2.0 * i;
  }
}

int main() {
  S s;
  s.v.resize(s.n);
  std::vector<double> buffer(s.n);
  scratch_buffer = buffer.data();
  run(s);
}

// CHECK: {{.*}}hidden_global_pointer_write.cpp:17:5: error: parallel_for 'fill' writes through global variable 'scratch_buffer', a pointer; the memory it points to is the slave's own, so the master and the other slaves never see the write: put the data in the state (a std::vector field of 'S') and write it there
// CHECK-NOT: error:
