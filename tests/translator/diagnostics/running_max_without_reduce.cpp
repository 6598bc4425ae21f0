// A running maximum written without reduce(): the error names reduce(max: ...), not reduce(+).
#include <vector>

#pragma mssp state
struct S {
  int n = 8;
  int longest = 0;
  std::vector<int> runs;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for longest_run
  for (int i = 0; i < s.n; ++i) {
    if (s.runs[i] > s.longest) s.longest = s.runs[i];
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}running_max_without_reduce.cpp:15:34: error: parallel_for 'longest_run' writes state field 'longest' as a whole; iterations run at once on different nodes, so a write must go to longest[i] (or a member or row of it), or the field must be listed in reduce(max: longest)
