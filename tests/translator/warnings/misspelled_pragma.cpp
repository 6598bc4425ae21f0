// A misspelled directive is named, and the translation goes on without it.
#include <vector>

#pragma mssp state
struct S {
  std::vector<double> v;
  double total = 0;
};

#pragma mssp program
void run(S& s) {
// CHECK: misspelled_pragma.cpp:[[@LINE+1]]:9: warning: '#pragma msp' is not an msspc directive, and is ignored; did you mean '#pragma mssp'?
#pragma msp block first
#pragma mssp block sum
  for (double x : s.v) s.total += x;
// CHECK: misspelled_pragma.cpp:[[@LINE+1]]:9: warning: '#pragma MSSP' is not an msspc directive, and is ignored; did you mean '#pragma mssp'?
#pragma MSSP block second
#pragma mssp block twice
  s.total *= 2;
// CHECK: misspelled_pragma.cpp:[[@LINE+1]]:9: warning: '#pragma mpss' is not an msspc directive, and is ignored; did you mean '#pragma mssp'?
#pragma mpss block third
#pragma mssp block once_more
  s.total += 0;
}

int main() {
  S s;
  s.v = {1, 2, 3};
  run(s);
  return s.total == 12 ? 0 : 1;
}
