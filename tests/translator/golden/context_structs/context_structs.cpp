// Helpers that take their fields in small context structs: an aggregate of references (const
// ones are read; a non-const one may be written, like a parameter taking one), and a view
// class built from a field by its constructor. The block 'scale' writes 'gains' only through
// the aggregate 'Outputs'; the reduce(+) loop adds into 'total' through a view.
#include <cstdio>
#include <vector>

#pragma mssp state
struct Gains {
  std::vector<double> input;
  std::vector<double> factor;
  std::vector<double> gains;
  std::vector<double> total;
};

struct Inputs {
  const std::vector<double>& input;
  const std::vector<double>& factor;
};
struct Outputs {
  std::vector<double>& gains;
};

// A view over a field, as a helper sees it.
class Values {
 public:
  explicit Values(std::vector<double>& values) : values_(values.data()) {}
  double& operator[](std::size_t i) const { return values_[i]; }

 private:
  double* values_;
};

void scaleAll(const Inputs& in, const Outputs& out) {
  for (std::size_t i = 0; i < in.input.size(); ++i) out.gains[i] = in.input[i] * in.factor[i];
}

void addInto(Values total, double x) { total[0] += x; }

#pragma mssp program
void gains(Gains& s) {
#pragma mssp block scale
  {
    const Inputs in{s.input, s.factor};
    const Outputs out{s.gains};
    scaleAll(in, out);
  }
#pragma mssp parallel_for sum chunk(4) reduce(+: total)
  for (int i = 0; i < 16; ++i) addInto(Values(s.total), s.gains[i]);
}

int main() {
  Gains s;
  s.input.assign(16, 2.0);
  s.factor.assign(16, 0.25);
  s.gains.assign(16, 0.0);
  s.total.assign(1, 0.0);
  gains(s);
  std::printf("%g %g\n", s.gains[3], s.total[0]);
}
