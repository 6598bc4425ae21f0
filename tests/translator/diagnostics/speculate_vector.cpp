#include <vector>

#pragma mssp state
struct S {
  std::vector<double> v;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first speculate(v: last)
  { s.v.push_back(1); }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}speculate_vector.cpp:10:36: error: speculate() names 'v' of type std::vector<double>; only arithmetic scalar fields can be predicted
