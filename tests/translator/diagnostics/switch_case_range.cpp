// A GNU case range in the program function's switch is refused: one label per value.
#pragma mssp state
struct S {
  int mode = 0;
  double total = 0;
};

#pragma mssp program
void run(S& s) {
  switch (s.mode) {
    case 0 ... 3:
#pragma mssp block add
      s.total += 1;
      break;
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}switch_case_range.cpp:11:5: error: a case range 'case A ... B:' in the program function's switch; write one label per value, or test the range with an if
