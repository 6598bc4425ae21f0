// msspc's outputs: checked against what the translation read and against each other before
// anything is written, then written whole to temporaries and renamed into place together, so
// that no failure leaves a new master beside an old slave, or a program overwritten.
#include "msspc/Translator.h"

#include "llvm/ADT/SmallString.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/Path.h"
#include "llvm/Support/raw_ostream.h"

#include <csignal>

namespace msspc {
namespace {

namespace fs = llvm::sys::fs;

// The file `path` names, its symbolic links followed; for a file that does not exist yet, its
// folder's real path and its name (so that two spellings of one new file compare equal).
std::string target(const std::string& path) {
  llvm::SmallString<256> real;
  if (!fs::real_path(path, real)) return std::string(real);
  llvm::SmallString<256> folder(llvm::sys::path::parent_path(path));
  if (folder.empty()) folder = ".";
  if (fs::real_path(folder, real)) return path;
  llvm::sys::path::append(real, llvm::sys::path::filename(path));
  return std::string(real);
}

}  // namespace

std::string whyNotWritable(const std::vector<OutputFile>& outputs, const ProgramModel& model) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const OutputFile& out = outputs[i];
    const std::string named = out.what + " '" + out.path + "'";
    const std::string file = target(out.path);
    fs::file_status status;
    if (!fs::status(file, status)) {
      if (fs::is_directory(status)) return named + " is a folder";
      if (!fs::is_regular_file(status)) return named + " is not a regular file (a device, a pipe or a socket)";
    } else if (!fs::is_directory(llvm::sys::path::parent_path(file))) {
      return named + ": its folder does not exist";
    }
    for (const std::string& input : model.input_files)
      if (target(input) == file)
        return named + " is " + (input == model.input_files.front() ? "the program" : "a file the program includes") +
               ", '" + input + "'";
    for (std::size_t j = 0; j < i; ++j)
      if (target(outputs[j].path) == file) return named + " is also " + outputs[j].what + " '" + outputs[j].path + "'";
  }
  return "";
}

std::string writeTogether(const std::vector<OutputFile>& outputs) {
  // Past `ulimit -f` a write fails with EFBIG instead of the signal killing msspc and leaving a
  // temporary behind.
  std::signal(SIGXFSZ, SIG_IGN);
  std::vector<std::string> temporaries;
  auto removeTemporaries = [&temporaries] {
    for (const std::string& temporary : temporaries) fs::remove(temporary);
  };
  for (const OutputFile& out : outputs) {
    const std::string file = target(out.path);
    int fd = -1;
    llvm::SmallString<256> temporary;
    if (std::error_code error = fs::createUniqueFile(file + ".msspc-%%%%%%", fd, temporary)) {
      removeTemporaries();
      return "cannot write " + out.what + " '" + out.path + "': " + error.message();
    }
    temporaries.push_back(std::string(temporary));
    llvm::raw_fd_ostream stream(fd, /*shouldClose=*/true);
    stream << out.text;
    stream.close();
    if (stream.has_error()) {
      const std::string reason = stream.error().message();
      stream.clear_error();
      removeTemporaries();
      return "cannot write " + out.what + " '" + out.path + "': " + reason;
    }
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (std::error_code error = fs::rename(temporaries[i], target(outputs[i].path))) {
      removeTemporaries();
      return "cannot write " + outputs[i].what + " '" + outputs[i].path + "': " + error.message();
    }
  }
  return "";
}

}  // namespace msspc
