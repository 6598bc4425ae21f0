// Nested structs in the state: one trivially copyable, one holding vectors (msspc writes its
// codec), and a vector of such structs moved element by element.
#include <array>
#include <cstdio>
#include <vector>

namespace scene {

struct Vec3 {
  double x, y, z;
};

struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<int> indices;
};

#pragma mssp state
struct Scene {
  Vec3 light{0, 0, 1};
  std::array<double, 3> ambient{};
  Mesh mesh;
  std::vector<Mesh> parts;
  double area = 0;
};

#pragma mssp program
void measure(Scene& s) {
#pragma mssp block scale
  {
    for (Vec3& v : s.mesh.vertices) v.z *= s.light.z;
    s.ambient[0] = 0.1;
  }
#pragma mssp parallel_for parts chunk(1) reduce(+: area)
  for (int i = 0; i < static_cast<int>(s.parts.size()); ++i) {
    s.parts[i].indices.push_back(i);
    s.area += static_cast<double>(s.parts[i].vertices.size());
  }
}

}  // namespace scene

int main() {
  scene::Scene s;
  s.mesh.vertices = {{0, 0, 1}, {1, 0, 2}};
  s.parts.resize(3);
  scene::measure(s);
  std::printf("%g %zu\n", s.area, s.parts[2].indices.size());
}
