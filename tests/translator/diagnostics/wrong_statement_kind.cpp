// parallel_for must annotate a counted for loop, not a while loop.
#pragma mssp state
struct S {
  int n = 0;
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for sweep
  while (s.x < 3) {
    s.x += 1;
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}wrong_statement_kind.cpp:11:3: error: '#pragma mssp parallel_for' must annotate a for loop 'for (int i = A; i < B; ++i)' of the program function, not a while loop
