// A segmented sieve of Eratosthenes: counts the primes below LIMIT. The primes up to
// sqrt(LIMIT) come from a plain sieve first; then every segment of 2^18 numbers is sieved by
// them on its own, and the counts and a checksum (the sum of the primes, mod 2^64) are added
// up as reduce(+) fields. The count of every segment is kept too.
//   sieve [LIMIT]
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Sieve {
  long limit = 0;
  long segment_size = 1L << 18;
  std::vector<long> base_primes;      // the primes p with p * p < limit
  std::vector<long> segment_count;    // primes in each segment
  long count = 0;
  std::uint64_t prime_sum = 0;
};

#pragma mssp program
void sieve(Sieve& s) {
#pragma mssp block base
  {
    long root = 1;
    while ((root + 1) * (root + 1) < s.limit) ++root;
    std::vector<char> composite(root + 1, 0);
    for (long p = 2; p <= root; ++p) {
      if (composite[p]) continue;
      s.base_primes.push_back(p);
      for (long m = p * p; m <= root; m += p) composite[m] = 1;
    }
  }
  const long segments = (s.limit + s.segment_size - 1) / s.segment_size;
#pragma mssp parallel_for segment reduce(+: count, prime_sum)
  for (long g = 0; g < segments; ++g) {
    const long lo = g * s.segment_size;
    const long hi = std::min(lo + s.segment_size, s.limit);
    std::vector<char> composite(hi - lo, 0);
    for (long p : s.base_primes) {
      if (p * p >= hi) break;
      for (long m = std::max(p * p, (lo + p - 1) / p * p); m < hi; m += p) composite[m - lo] = 1;
    }
    long found = 0;
    for (long v = std::max(lo, 2L); v < hi; ++v) {
      if (composite[v - lo]) continue;
      ++found;
      s.prime_sum += static_cast<std::uint64_t>(v);
    }
    s.segment_count[g] = found;
    s.count += found;
  }
}

int main(int argc, char** argv) {
  Sieve s;
  s.limit = argc > 1 ? std::atol(argv[1]) : 1500000000L;
  if (s.limit < 2) {
    std::fprintf(stderr, "sieve: need LIMIT >= 2\n");
    return 2;
  }
  s.segment_count.assign((s.limit + s.segment_size - 1) / s.segment_size, 0);

  const auto started = std::chrono::steady_clock::now();
  sieve(s);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;

  long densest = 0;
  for (std::size_t g = 0; g < s.segment_count.size(); ++g)
    if (s.segment_count[g] > s.segment_count[densest]) densest = g;
  std::printf("primes below %ld: %ld\n", s.limit, s.count);
  std::printf("sum of primes mod 2^64: %llu\n", static_cast<unsigned long long>(s.prime_sum));
  std::printf("base primes %zu, segments %zu, densest segment %ld (%ld primes), last %ld\n", s.base_primes.size(),
              s.segment_count.size(), densest, s.segment_count[densest], s.segment_count.back());
  std::printf("time_seconds: %.3f\n", elapsed.count());
  return 0;
}
