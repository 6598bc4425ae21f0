#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
  double* target = &s.x;
#pragma mssp block first
  { *target = 1; }
}

int main() {}

// CHECK: {{.*}}pointer_local.cpp:8:11: error: local 'target' of the program function has type double *; locals are checkpointed by the master and travel to slaves, so they must be trivially copyable values (no pointers, references, arrays or static storage): keep larger data in the state
