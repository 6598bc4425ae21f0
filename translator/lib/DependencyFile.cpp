// The dependency file msspc writes for build systems (--dependency-file): Make syntax, the
// form gcc -MD and clang -MF write, which Ninja and CMake's DEPFILE read.
#include "msspc/Translator.h"

namespace msspc {
namespace {

// Make's escapes: a space or '#' behind a backslash, '$' doubled.
std::string makeEscaped(const std::string& path) {
  std::string escaped;
  for (char c : path) {
    if (c == ' ' || c == '#') escaped += '\\';
    if (c == '$') escaped += '$';
    escaped += c;
  }
  return escaped;
}

}  // namespace

std::string dependencyFile(const ProgramModel& model, const std::string& target) {
  std::string text = makeEscaped(target) + ":";
  for (const std::string& input : model.input_files) text += " \\\n  " + makeEscaped(input);
  return text + "\n";
}

}  // namespace msspc
