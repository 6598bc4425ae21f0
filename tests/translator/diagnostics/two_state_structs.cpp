#pragma mssp state
struct A {
  double x = 0;
};

#pragma mssp state
struct B {
  double y = 0;
};

#pragma mssp program
void run(A& s) {
#pragma mssp block first
  { s.x = 1; }
}

int main() {
  A s;
  run(s);
}

// CHECK: {{.*}}two_state_structs.cpp:7:1: error: a second state struct 'B'; a program has exactly one '#pragma mssp state': make one a member of the other
// CHECK: {{.*}}two_state_structs.cpp:2:1: note: the first state struct is here
