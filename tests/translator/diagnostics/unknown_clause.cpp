#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first chunk(4)
  { s.x = 1; }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}unknown_clause.cpp:8:26: error: clause 'chunk' is not allowed on 'block'; a block takes only speculate(FIELD: PREDICTOR, ...)
