// Writes into built-in arrays are writes: a field that is an array, an array member of a
// struct field, an array member of a vector's element, in a block and in a parallel_for.
// (They were once taken for reads: the array's decay to a pointer hid the subscript, and a
// k-means kept its centroids in double[4] and silently stopped after 2 iterations, not 62.)
#include <vector>

struct Point {
  double x[2];
  double y;
};

#pragma mssp state
struct Arrays {
  std::vector<Point> a, b, c;
  Point e;
  double f[3];
};

#pragma mssp program
void fill(Arrays& s) {
  const int n = static_cast<int>(s.a.size());
#pragma mssp block element_member
  {
    for (int k = 0; k < 2; ++k) s.c[0].x[k] = 2;
  }
#pragma mssp block array_fields
  {
    s.e.x[0] = 2;
    s.f[1] = 3;
    s.f[2] += 1;
  }
#pragma mssp parallel_for per_point chunk(4)
  for (int i = 0; i < n; ++i) {
    s.a[i].x[1] = s.b[i].y;
  }
}

int main() {
  Arrays s;
  s.a.resize(8);
  s.b.resize(8);
  s.c.resize(1);
  fill(s);
  return s.f[1] == 3 ? 0 : 1;
}
