// k-means (Lloyd's algorithm) on POINTS points in 4 dimensions drawn around K hidden centres.
// Each iteration assigns every point to its nearest centroid, summing the coordinates and
// counts per cluster as reduce(+) fields, then moves the centroids to the means. Stops when no
// point changes cluster or after 100 iterations.
//   kmeans [POINTS] [K]
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

constexpr int kDims = 4;

struct Point {
  double x[kDims];
};

#pragma mssp state
struct Clustering {
  int k = 0;
  int max_iterations = 100;
  std::vector<Point> points;
  std::vector<int> cluster;       // nearest centroid of each point
  std::vector<Point> centroids;
  std::vector<double> sums;       // sums[c * kDims + d], sized by main
  std::vector<long> counts;       // points per cluster
  long changed = 0;               // points that changed cluster in the last iteration
  int iterations = 0;
};

static double distance2(const Point& a, const Point& b) {
  double d2 = 0;
  for (int d = 0; d < kDims; ++d) d2 += (a.x[d] - b.x[d]) * (a.x[d] - b.x[d]);
  return d2;
}

#pragma mssp program
void cluster_points(Clustering& s) {
  const int n = static_cast<int>(s.points.size());
  do {
#pragma mssp block reset
    {
      std::fill(s.sums.begin(), s.sums.end(), 0.0);
      std::fill(s.counts.begin(), s.counts.end(), 0L);
      s.changed = 0;
    }
#pragma mssp parallel_for assign chunk(8192) reduce(+: sums, counts, changed)
    for (int i = 0; i < n; ++i) {
      int best = 0;
      double best_d2 = distance2(s.points[i], s.centroids[0]);
      for (int c = 1; c < s.k; ++c) {
        const double d2 = distance2(s.points[i], s.centroids[c]);
        if (d2 < best_d2) {
          best_d2 = d2;
          best = c;
        }
      }
      if (best != s.cluster[i]) s.changed += 1;
      s.cluster[i] = best;
      for (int d = 0; d < kDims; ++d) s.sums[best * kDims + d] += s.points[i].x[d];
      s.counts[best] += 1;
    }
#pragma mssp block move_centroids
    {
      for (int c = 0; c < s.k; ++c) {
        if (s.counts[c] == 0) continue;
        Point mean;  // assigned whole: msspc misses writes into s.centroids[c].x[d] (README.md)
        for (int d = 0; d < kDims; ++d) mean.x[d] = s.sums[c * kDims + d] / s.counts[c];
        s.centroids[c] = mean;
      }
      s.iterations += 1;
    }
  } while (s.changed > 0 && s.iterations < s.max_iterations);
}

// A counter-based generator (splitmix64 of the counter): the same numbers in every build.
static double uniform(std::uint64_t counter) {
  std::uint64_t z = counter * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (z >> 11) * 0x1.0p-53;
}

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 1000000;
  Clustering s;
  s.k = argc > 2 ? std::atoi(argv[2]) : 16;
  if (n < 1 || s.k < 1 || s.k > n) {
    std::fprintf(stderr, "kmeans: need 1 <= K <= POINTS\n");
    return 2;
  }
  // Hidden centres on a lattice, points scattered around them by sums of uniforms.
  s.points.resize(n);
  for (int i = 0; i < n; ++i) {
    const int centre = static_cast<int>(uniform(8ull * i) * s.k);
    for (int d = 0; d < kDims; ++d) {
      const double spread = uniform(8ull * i + 1 + d) + uniform(8ull * i + 5 + d % 3) - 1.0;
      s.points[i].x[d] = ((centre >> d) & 3) * 2.0 + 1.5 * spread;
    }
  }
  s.cluster.assign(n, -1);
  s.sums.assign(s.k * kDims, 0.0);  // sized here: the program only clears them (see README.md)
  s.counts.assign(s.k, 0);
  for (int c = 0; c < s.k; ++c) s.centroids.push_back(s.points[(static_cast<long>(c) * 7919) % n]);

  const auto started = std::chrono::steady_clock::now();
  cluster_points(s);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;

  std::printf("points %d k %d iterations %d changed %ld\n", n, s.k, s.iterations, s.changed);
  long checksum = 0;
  for (int i = 0; i < n; ++i) checksum += static_cast<long>(s.cluster[i]) * (i % 1000 + 1);
  std::printf("assignment checksum %ld\n", checksum);
  for (int c = 0; c < s.k; ++c) {
    std::printf("cluster %d size %ld\n", c, s.counts[c]);
    for (int d = 0; d < kDims; ++d) std::printf("reduced centroid_%d_%d %a\n", c, d, s.centroids[c].x[d]);
  }
  std::printf("time_seconds: %.3f\n", elapsed.count());
  return 0;
}
