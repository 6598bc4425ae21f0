// A pointer deep inside the state: the element type of a vector in a nested struct.
#include <vector>

struct Graph {
  std::vector<int*> owners;
};

#pragma mssp state
struct S {
  Graph graph;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first
  { s.graph.owners.clear(); }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}pointer_in_nested_state.cpp:10:9: error: state field 'graph.owners[]' is a pointer (int *); nodes share no memory: store an index into a std::vector of the state instead
