// A block pragma followed by the end of a compound statement annotates nothing.
#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first
  { s.x = 1; }
#pragma mssp block dangling
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}attached_to_nothing.cpp:12:1: error: '#pragma mssp block' attaches to nothing: the next line must begin a statement of the program function
// CHECK: {{.*}}attached_to_nothing.cpp:11:14: note: directive is here
