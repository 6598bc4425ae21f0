// A block directive before a case label would mark the label: it belongs after it.
#pragma mssp state
struct S {
  int mode = 0;
  double total = 0;
};

#pragma mssp program
void run(S& s) {
  switch (s.mode) {
#pragma mssp block add
    case 0:
      s.total += 1;
      break;
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}block_on_case_label.cpp:12:5: error: '#pragma mssp block' must annotate a statement of the program function, not a case label: put the directive on the line after the label, before the statement it marks
