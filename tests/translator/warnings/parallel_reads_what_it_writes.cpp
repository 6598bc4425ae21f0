// A parallel_for that writes f[k] and reads f a halo away reads, in each instance, the values
// from before the loop, where the sequential program reads what an earlier iteration wrote:
// named, and translated as written. Reading one field and writing another is not named, nor
// is a whole read (it may be of other members), nor a read of the own element.
#include <utility>
#include <vector>

struct Particle {
  double x = 0, v = 0;
};

#pragma mssp state
struct S {
  int n = 4;
  std::vector<double> f, g;
  std::vector<Particle> p;
};

#pragma mssp program
void run(S& s) {
  const int n = s.n;
// CHECK: parallel_reads_what_it_writes.cpp:[[@LINE+1]]:1: warning: parallel_for 'running_sum' writes 'f' at its own elements and reads it at neighbouring ones; its instances run at once and read the values from before the loop, where the sequential program reads what an earlier iteration wrote, so the answer depends on how the loop is cut: read one field and write another (and std::swap them after the loop)
#pragma mssp parallel_for running_sum chunk(2)
  for (int k = 1; k < n * n; ++k) s.f[k] = s.f[k - 1] + 1;
// CHECK: parallel_reads_what_it_writes.cpp:[[@LINE+1]]:1: warning: parallel_for 'wrapped' writes 'f'
#pragma mssp parallel_for wrapped chunk(2)
  for (int k = 0; k < n * n; ++k) {
    const int i = k / n, j = k % n;
    s.f[k] = s.f[((i + 1) % n) * n + j];
  }
// CHECK-NOT: warning:
#pragma mssp parallel_for double_buffered chunk(2)
  for (int k = 1; k < n * n - 1; ++k) s.g[k] = s.f[k - 1] + s.f[k + 1] + s.g[k];
  std::swap(s.f, s.g);
#pragma mssp parallel_for members chunk(2)
  for (int k = 0; k < n; ++k) s.p[k].v = s.p[(k + 1) % n].x - s.p[k].x;
}

int main() {
  S s;
  s.f.assign(16, 1.0);
  s.g = s.f;
  s.p.resize(4);
  run(s);
  return 0;
}
