// libFuzzer target: the multipath command line (radiosity::parseCommandLine, which the
// sequential multipath and the cluster master both use). The input is the arguments, separated
// by NUL bytes. Every argument list must be read or refused with one line (the parser returns 0
// after --help, 2 after refusing): any exception out of it (std::stoi's "stoi", a bad_alloc),
// a crash or undefined behaviour is a defect.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "command_line.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words{"multipath"};
  std::string word;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] != 0) {
      word += static_cast<char>(data[i]);
      continue;
    }
    words.push_back(word);
    word.clear();
  }
  if (!word.empty()) words.push_back(word);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  radiosity::CommandLine line;
  radiosity::parseCommandLine(static_cast<int>(words.size()), argv.data(), line);
  return 0;
}
