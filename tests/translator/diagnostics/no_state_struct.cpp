struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) { (void)s; }

int main() {}

// CHECK: {{.*}}no_state_struct.cpp:1:1: error: no state struct: mark the struct that blocks share with '#pragma mssp state' on the line before it
