#pragma mssp state
struct S {
  double x = 0;
  double* cursor = nullptr;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first
  { s.x = 1; }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}pointer_in_state.cpp:4:11: error: state field 'cursor' is a pointer (double *); nodes share no memory: store an index into a std::vector of the state instead
