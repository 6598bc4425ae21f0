#include <vector>

#pragma mssp state
struct S {
  std::vector<double> histogram;
};

#pragma mssp program scratch(histogram)
void run(S& s) {
#pragma mssp parallel_for count reduce(+: histogram)
  for (int i = 0; i < 64; ++i) s.histogram[i % 4] += 1;
}

int main() {
  S s;
  s.histogram.resize(4);
  run(s);
}

// CHECK: {{.*}}scratch_reduced.cpp:10:43: error: reduce(+) names scratch field 'histogram'; the master adds the partial sums of a reduction, so its result would have to come back to the master, while a scratch field's rows stay on the slaves: reduce into a field that is not scratch, or remove 'histogram' from the program's scratch()
