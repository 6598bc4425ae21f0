#pragma mssp state
struct S {
  double x = 0;
};

bool keep_going(const S& s);

#pragma mssp program
void run(S& s) {
  while (keep_going(s)) {
#pragma mssp block grow
    { s.x += 1; }
  }
}

int main() {}

// CHECK: {{.*}}impure_condition.cpp:10:10: error: the program function's control flow calls 'keep_going', which msspc cannot prove pure; the master may evaluate this expression again after a misprediction: mark the function '#pragma mssp pure' if it writes nothing, or call it in a block
