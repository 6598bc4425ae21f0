// Locals of the program function travel with the instances that read them; two loops reuse
// the name 'k', so the Frame keeps them apart.
#include <cstdio>
#include <vector>

#pragma mssp state
struct Buckets {
  std::vector<double> values;
  int size = 0;
};

#pragma mssp program
void spread(Buckets& s) {
  double scale = 2.0;
  const int n = s.size;
  for (int k = 0; k < 2; ++k) {
#pragma mssp parallel_for first chunk(4)
    for (int i = 0; i < n; ++i) {
      s.values[i] += scale * k;
    }
    scale = scale * 1.5;
  }
  for (int k = 3; k > 0; --k) {
#pragma mssp block last
    { s.values[0] -= k * scale; }
  }
}

int main() {
  Buckets s;
  s.size = 8;
  s.values.assign(8, 1.0);
  spread(s);
  std::printf("%g %g\n", s.values[0], s.values[7]);
}
