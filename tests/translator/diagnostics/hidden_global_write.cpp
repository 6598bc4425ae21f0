// A block that counts its runs in a global: the count stays on the slave that ran it.
#pragma mssp state
struct S {
  double x = 0;
};

int runs = 0;

#pragma mssp program
void run(S& s) {
#pragma mssp block step
  {
    s.x += 1;
    ++runs;
  }
}

int main() {
  S s;
  run(s);
  return runs == 1 ? 0 : 1;
}

// CHECK: {{.*}}hidden_global_write.cpp:14:7: error: block 'step' writes global variable 'runs'; every node has its own copy of it, so the write stays on the slave that ran the block (and is made again when a squashed instance runs again): put it in the state (a field of 'S')
// CHECK-NOT: error:
