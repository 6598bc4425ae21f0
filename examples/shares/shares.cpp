// Power shared along links, the shape of the radiosity solver's deferred iterations: one block
// builds a vector the state starts without (the divisors), the next blocks read it whole
// while it is still being computed, a parallel_for scatters into a reduce(+) vector.
//   shares [NODES] [ROUNDS]
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Network {
  int nodes = 0;
  int rounds = 0;
  std::vector<int> degree;       // links leaving each node
  std::vector<double> divisor;   // built by the program: empty until then
  std::vector<double> unshot;    // power each node still has to send
  std::vector<double> share;     // power per link, this round
  std::vector<double> received;  // power arriving, this round
  double stranded = 0;           // power of nodes without links
  double absorbed = 0;
  int round = 0;
};

static std::vector<double> divisors(const std::vector<int>& degree) {
  std::vector<double> result(degree.size());
  for (std::size_t i = 0; i < degree.size(); ++i) result[i] = degree[i];
  return result;
}

static std::vector<double> shares(const std::vector<double>& unshot, const std::vector<double>& divisor,
                                  double& stranded) {
  std::vector<double> result(unshot.size());
  for (std::size_t i = 0; i < unshot.size(); ++i) {
    const double d = divisor.at(i);  // throws if the divisors have not arrived
    if (d > 0) result[i] = unshot[i] / d;
    else stranded += unshot[i];
  }
  return result;
}

#pragma mssp program
void spread(Network& s) {
#pragma mssp block build_divisors
  s.divisor = divisors(s.degree);
  while (s.round < s.rounds) {
#pragma mssp block compute_shares
    s.share = shares(s.unshot, s.divisor, s.stranded);
#pragma mssp parallel_for scatter chunk(8) reduce(+: received)
    for (int i = 0; i < s.nodes; ++i) {
      for (int k = 1; k <= s.degree[i]; ++k) s.received[(i + k) % s.nodes] += 0.5 * s.share[i];
    }
#pragma mssp block absorb
    {
      for (int i = 0; i < s.nodes; ++i) {
        s.absorbed += 0.5 * s.received[i];
        s.unshot[i] = s.received[i] * 0.5;
        s.received[i] = 0;
      }
      s.round += 1;
    }
  }
}

int main(int argc, char** argv) {
  Network s;
  s.nodes = argc > 1 ? std::atoi(argv[1]) : 64;
  s.rounds = argc > 2 ? std::atoi(argv[2]) : 6;
  if (s.nodes < 1 || s.rounds < 0) {
    std::fprintf(stderr, "shares: need at least one node and 0 or more rounds\n");
    return 2;
  }
  for (int i = 0; i < s.nodes; ++i) s.degree.push_back(i % 4);
  s.unshot.assign(s.nodes, 1.0);
  s.received.assign(s.nodes, 0.0);
  spread(s);
  double left = 0;
  for (double u : s.unshot) left += u;
  std::printf("rounds %d\n", s.round);
  // Computed from the reduce(+) of `received`: the same bits for any K.
  std::printf("reduced absorbed %a\n", s.absorbed);
  std::printf("reduced stranded %a\n", s.stranded);
  std::printf("reduced left %a\n", left);
  return 0;
}
