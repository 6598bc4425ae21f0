// A reduced field may only be added to inside its parallel_for.
#include <vector>

#pragma mssp state
struct S {
  int n = 8;
  double total = 0;
  std::vector<double> v;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for sum reduce(+: total)
  for (int i = 0; i < s.n; ++i) {
    if (s.total < 100) s.total += s.v[i];
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}reduce_read.cpp:15:11: error: parallel_for 'sum' reads reduce(+) field 'total'; inside the loop a reduced field may only be added to ('total += x' or 'total[k] += x'), because each chunk starts from zero and the partial sums are added at commit
