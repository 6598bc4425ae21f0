// A block's name becomes an identifier in the generated code: a keyword is refused.
#pragma mssp state
struct S {
  int n = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block class
  s.n = 1;
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}block_named_keyword.cpp:9:20: error: 'class' is a C++ keyword and cannot name a block: the name becomes an identifier in the generated code; choose another
