// A reduce(max) field may be read only inside its running-maximum update: elsewhere a chunk
// would see its own partial maximum, not the loop's.
#include <algorithm>
#include <vector>

#pragma mssp state
struct S {
  int n = 8;
  double peak = 0;
  std::vector<double> v, scaled;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for scale reduce(max: peak)
  for (int i = 0; i < s.n; ++i) {
    s.peak = std::max(s.peak, s.v[i]);
    s.scaled[i] = s.v[i] / s.peak;
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}reduce_max_read.cpp:18:30: error: parallel_for 'scale' reads reduce(max) field 'peak' other than as a running maximum; inside the loop it may only be updated as 'peak = std::max(peak, x)' or 'if (x > peak) peak = x' (also element by element), because each chunk starts from the lowest value and the master keeps the largest of the partials
