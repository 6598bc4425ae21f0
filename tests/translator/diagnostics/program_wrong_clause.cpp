#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program chunk(4)
void run(S& s) {
#pragma mssp block first
  { s.x = 1; }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}program_wrong_clause.cpp:6:22: error: clause 'chunk' is not allowed on 'program'; a program takes only scratch(FIELD, ...)
