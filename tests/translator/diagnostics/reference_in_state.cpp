#pragma mssp state
struct S {
  double x = 0;
  const double& scale;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first
  { s.x = s.scale; }
}

int main() {}

// CHECK: {{.*}}reference_in_state.cpp:4:17: error: state field 'scale' is a reference (const double &); nodes share no memory: store the value itself, or an index into a std::vector of the state
