#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first speculat(x: last)
  { s.x = 1; }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}misspelled_clause.cpp:8:26: error: unknown clause 'speculat' on 'block' (did you mean 'speculate'?); a block takes only speculate(FIELD: PREDICTOR, ...)
