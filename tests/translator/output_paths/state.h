// The state of output_paths/program.cpp, in a header of its own (an input msspc must not overwrite).
#pragma once
#include <vector>

#pragma mssp state
struct Field {
  std::vector<double> v = std::vector<double>(64);
  double total = 0;
};
