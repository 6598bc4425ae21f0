#pragma mssp state
struct S {
  double x = 0;
};

void run(S& s) { s.x = 1; }

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}no_program_function.cpp:1:1: error: no program function: mark the function to parallelize with '#pragma mssp program' on the line before it
