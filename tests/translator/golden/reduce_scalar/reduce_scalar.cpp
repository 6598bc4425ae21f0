// A dot product: reduce(+) of a scalar over a parallel_for with the default chunk.
#include <cstdio>
#include <vector>

#pragma mssp state
struct Vectors {
  std::vector<double> a;
  std::vector<double> b;
  double dot = 0;
};

#pragma mssp program
void dot(Vectors& s) {
#pragma mssp parallel_for multiply reduce(+: dot)
  for (std::size_t i = 0; i < s.a.size(); ++i) {
    s.dot += s.a[i] * s.b[i];
  }
}

int main() {
  Vectors s;
  s.a.assign(1000, 0.5);
  s.b.assign(1000, 2.0);
  dot(s);
  std::printf("%.17g\n", s.dot);
}
