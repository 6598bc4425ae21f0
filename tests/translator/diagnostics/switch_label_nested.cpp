// The master runs a switch of the program function as a chain of tests: a case label inside a
// nested statement of the switch (Duff's device) is refused.
#pragma mssp state
struct S {
  int mode = 0;
  double total = 0;
};

#pragma mssp program
void run(S& s) {
  switch (s.mode) {
    case 0:
      if (s.total > 1) {
      case 1:
#pragma mssp block add
        s.total += 1;
      }
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}switch_label_nested.cpp:11:3: error: a switch in the program function whose case labels are not statements of its braced body (a label inside a nested statement, or no braces); the master runs a switch as a chain of tests: put every label directly in the switch's { }, or write the switch inside a block
