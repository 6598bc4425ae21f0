#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp blok first
  { s.x = 1; }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}unknown_directive.cpp:8:14: error: unknown mssp directive 'blok' (did you mean 'block'?); the directives are state, program, block, parallel_for, sequential_for, cached and pure
