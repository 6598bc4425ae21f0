// A speculate() input the master always holds committed when it issues the block gets a
// warning (and --dump-blocks says why): the loop's bound reads it, or the block comes first.
#include <vector>

#pragma mssp state
struct S {
  int count = 4;
  double scale = 1;
  std::vector<double> v;
};

#pragma mssp program
void run(S& s) {
// CHECK: speculate_never_fires.cpp:[[@LINE+1]]:36: warning: block 'first' speculates 'scale', which can never fire: the block is issued first thing in the program function, when no block has run yet, so its inputs are committed; remove it from speculate()
#pragma mssp block first speculate(scale: last)
  s.scale = s.scale * 2;
  for (int round = 0; round < 3; ++round) {
#pragma mssp block grow
    s.count += 1;
// CHECK: speculate_never_fires.cpp:[[@LINE+1]]:42: warning: parallel_for 'fill' speculates 'count', which can never fire: the master waits for 'count' to commit at speculate_never_fires.cpp:[[@LINE+2]], just before it issues the block (a loop bound, a halo offset or an initialiser reads it), so the block always reads the committed value; remove it from speculate()
#pragma mssp parallel_for fill speculate(count: last)
    for (int i = 0; i < s.count; ++i) s.v[i] = s.scale / s.count;
  }
}

int main() {
  S s;
  s.v.assign(8, 0.0);
  run(s);
}
