// Swaps of vector fields: renamed by the runtime when nothing else in their block names the
// fields (`flip`, the two of `rotate`, the one in the program function), moved whole when
// something does (`peek`); a block left with nothing but renames is not issued at all.
#include <utility>
#include <vector>

#pragma mssp state
struct Grids {
  int n = 0;
  std::vector<float> u, v, w;
  std::vector<float> x, y;
  float seen = 0;
  int steps = 0;
};

#pragma mssp program
void step(Grids& s) {
  for (int t = 0; t < 4; ++t) {
#pragma mssp parallel_for blur chunk(16)
    for (int k = 1; k < s.n - 1; ++k) s.v[k] = (s.u[k - 1] + s.u[k] + s.u[k + 1]) / 3;
#pragma mssp block flip
    {
      s.steps += 1;
      std::swap(s.u, s.v);
    }
#pragma mssp block rotate
    {
      s.u.swap(s.w);
      std::swap(s.w, s.v);
    }
#pragma mssp block peek
    {
      s.seen += s.x[0];
      s.x.swap(s.y);
    }
    std::swap(s.y, s.x);
  }
}

int main() {
  Grids s;
  s.n = 64;
  s.u.assign(64, 1.0f);
  s.v = s.w = s.u;
  s.x.assign(2, 3.0f);
  s.y.assign(5, 4.0f);
  step(s);
  return s.steps == 4 ? 0 : 1;
}
