// Recursion reachable from a block, through two functions.
#pragma mssp state
struct S {
  long value = 0;
};

long odd(long n);
long even(long n) { return n == 0 ? 1 : odd(n - 1); }
long odd(long n) { return n == 0 ? 0 : even(n - 1); }

#pragma mssp program
void run(S& s) {
#pragma mssp block parity
  { s.value = even(s.value); }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}recursion.cpp:9:40: error: block 'parity' reaches recursion (even -> odd -> even); the master restarts work from stable points and blocks run to completion on a slave, so code reachable from a block may not recurse: rewrite it as a loop
// CHECK: {{.*}}recursion.cpp:13:14: note: block declared here
