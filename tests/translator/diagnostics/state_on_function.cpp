// '#pragma mssp state' must precede a struct definition.
#pragma mssp state
int not_a_struct();

#pragma mssp program
void run(int& s) { (void)s; }

int main() {}

// CHECK: {{.*}}state_on_function.cpp:3:1: error: '#pragma mssp state' must precede the definition of the state struct ('struct Name { ... };')
