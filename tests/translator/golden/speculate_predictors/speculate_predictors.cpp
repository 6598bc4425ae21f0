// speculate() with each predictor: every block may start before its input's producer
// commits, with the input predicted by last value, stride, fcm or dfcm.
#include <cstdio>
#include <vector>

#pragma mssp state
struct Walker {
  long position = 0;
  double heading = 0.5;
  int phase = 0;
  std::vector<long> trail;
};

#pragma mssp program
void walk(Walker& s) {
  for (int step = 0; step < 20; ++step) {
#pragma mssp block advance speculate(position: stride)
    { s.position += (step % 3 == 0) ? 2 : 1; }
#pragma mssp block turn speculate(heading: last, phase: fcm)
    {
      s.heading = -s.heading;
      s.phase = (s.phase + 1) % 4;
    }
#pragma mssp block record speculate(position: dfcm, phase: last)
    { s.trail[step] = s.position * 10 + s.phase; }
  }
}

int main() {
  Walker s;
  s.trail.resize(20);
  walk(s);
  std::printf("%ld %g\n", s.trail[19], s.heading);
}
