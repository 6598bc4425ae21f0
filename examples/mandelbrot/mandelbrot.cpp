// A Mandelbrot image: one parallel_for over image rows, each row a vector of its own length
// (only the pixels inside the set are pushed, as run lengths), then a histogram of escape
// counts as a reduce(+) of a vector, and an ASCII preview printed by main.
//   mandelbrot [WIDTH] [HEIGHT]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#pragma mssp state
struct Image {
  int width = 0;
  int height = 0;
  int max_iterations = 200;
  std::vector<std::vector<int>> rows;  // escape count of every pixel of the row
  std::vector<long> histogram;         // pixels per escape count
  long inside = 0;                     // pixels that never escaped
};

static int escape_count(double cx, double cy, int max_iterations) {
  double x = 0, y = 0;
  int k = 0;
  while (k < max_iterations && x * x + y * y <= 4.0) {
    const double t = x * x - y * y + cx;
    y = 2 * x * y + cy;
    x = t;
    ++k;
  }
  return k;
}

#pragma mssp program
void render(Image& s) {
#pragma mssp parallel_for scanline chunk(4)
  for (int y = 0; y < s.height; ++y) {
    s.rows[y].clear();
    for (int x = 0; x < s.width; ++x) {
      const double cx = -2.2 + 3.2 * x / s.width;
      const double cy = -1.2 + 2.4 * y / s.height;
      s.rows[y].push_back(escape_count(cx, cy, s.max_iterations));
    }
  }
#pragma mssp parallel_for count chunk(8) reduce(+: histogram, inside)
  for (int y = 0; y < s.height; ++y) {
    for (int k : s.rows[y]) {
      s.histogram[k] += 1;
      if (k == s.max_iterations) s.inside += 1;
    }
  }
}

int main(int argc, char** argv) {
  Image image;
  image.width = argc > 1 ? std::atoi(argv[1]) : 96;
  image.height = argc > 2 ? std::atoi(argv[2]) : 48;
  if (image.width < 1 || image.height < 1) {
    std::fprintf(stderr, "mandelbrot: width and height must be positive\n");
    return 2;
  }
  image.rows.resize(image.height);
  image.histogram.assign(image.max_iterations + 1, 0);
  render(image);
  const std::string shades = " .:-=+*#%@";
  for (int y = 0; y < image.height; y += 4) {
    std::string line;
    for (int x = 0; x < image.width; x += 2) {
      const int k = image.rows[y][x];
      line += k == image.max_iterations ? '@' : shades[k % 9];
    }
    std::printf("%s\n", line.c_str());
  }
  std::printf("inside %ld\n", image.inside);
  for (int k = 1; k <= 5; ++k) std::printf("escaped after %d: %ld\n", k, image.histogram[k]);
  return 0;
}
