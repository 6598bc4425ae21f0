#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp sequential_for rounds
  for (int k = 0; k < 4; ++k) {
#pragma mssp block inner
    { s.x += k; }
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}block_in_sequential_for.cpp:10:14: error: 'block inner' is inside sequential_for 'rounds'; a sequential_for's body is plain code run on one slave, so it cannot hold blocks: make the outer loop plain control flow of the program function, or merge the inner block into the outer one
// CHECK: {{.*}}block_in_sequential_for.cpp:8:14: note: sequential_for 'rounds' is here
