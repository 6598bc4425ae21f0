// A non-const reference bound to a reduced field is named as such: msspc does not follow the
// alias, so the body must add to the field itself.
#include <vector>

#pragma mssp state
struct S {
  std::vector<double> v;
  double total = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for add reduce(+: total)
  for (int i = 0; i < 3; ++i) {
    double& sum = s.total;
    sum += s.v[i];
  }
}

int main() {
  S s;
  s.v = {1, 2, 3};
  run(s);
}

// CHECK: {{.*}}reduce_bound_reference.cpp:15:21: error: parallel_for 'add' binds a non-const reference or pointer to reduce(+) field 'total'; inside the loop a reduced field may only be added to ('total += x' or 'total[k] += x'), because each chunk starts from zero and the partial sums are added at commit; msspc does not follow what is done through the alias, so work on the field itself
