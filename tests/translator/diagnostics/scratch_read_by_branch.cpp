#include <vector>

#pragma mssp state
struct S {
  std::vector<int> marks;
};

#pragma mssp program scratch(marks)
void run(S& s) {
#pragma mssp parallel_for mark
  for (int i = 0; i < 8; ++i) s.marks[i] = i % 3;
  if (s.marks[7] > 0) {
#pragma mssp parallel_for clear
    for (int i = 0; i < 8; ++i) s.marks[i] = 0;
  }
}

int main() {
  S s;
  s.marks.resize(8);
  run(s);
}

// CHECK: {{.*}}scratch_read_by_branch.cpp:12:9: error: the program function's control flow reads scratch field 'marks'; its rows stay on the slaves that wrote them and the master does not hold them: compute what the master needs in a block into a field that is not scratch (a count, a flag), or remove 'marks' from the program's scratch()
