#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
  int count = 0;
  while (count < 3) {
#pragma mssp block step
    {
      s.x += count;
      count += 1;
    }
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}block_writes_local.cpp:13:7: error: block 'step' writes local 'count' of the program function; blocks may read locals (their values travel with the instance) but never write them: make it a state field, or declare it inside the block
