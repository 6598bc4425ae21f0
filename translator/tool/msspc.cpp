// msspc PROGRAM.cpp -o OUTDIR [-p BUILD_DIR] [--root DIR] [--dependency-file FILE] [--dump-blocks]
//       [--no-line-directives]
//       [-- COMPILER_FLAGS]
// The thin command line over msspc_lib: parse the options, analyze, write or print.
#include "msspc/Translator.h"

#include <cstdio>
#include <iostream>
#include <string>
#include <sys/stat.h>

namespace {

const char* const kUsage =
    "usage: msspc PROGRAM.cpp -o OUTDIR [-p BUILD_DIR] [--root DIR] [--dependency-file FILE] [--dump-blocks]\n"
    "             [-- COMPILER_FLAGS...]\n"
    "\n"
    "Translates a C++17 program annotated with '#pragma mssp' into a master and a slave program\n"
    "that call the MPI speculation runtime libmssp (see translator/README.md).\n"
    "\n"
    "  -o OUTDIR       write OUTDIR/<stem>_master.cpp and OUTDIR/<stem>_slave.cpp\n"
    "  -p BUILD_DIR    read the compiler flags from BUILD_DIR/compile_commands.json\n"
    "  --root DIR      paths in generated comments are relative to DIR (default: PROGRAM's folder)\n"
    "  --dependency-file FILE\n"
    "                  also write FILE, in Make syntax: the master's path, then PROGRAM and every\n"
    "                  file it includes (for a build's DEPFILE)\n"
    "  --dump-blocks   print the analysis (fields, blocks, accesses, dependencies, branches) as JSON\n"
    "  --no-line-directives\n"
    "                  no '#line' directives in the output (by default they name the annotated file\n"
    "                  for its code, so compiler errors and debuggers land there)\n"
    "  -- FLAGS        compiler flags to parse PROGRAM with, e.g. -- -std=c++17 -Iinclude\n"
    "  --help          this text\n"
    "\n"
    "On any error msspc prints it in clang's format, writes nothing and exits with status 1.\n";

int usageError(const std::string& message) {
  std::cerr << "msspc: error: " << message << "\n" << "run 'msspc --help' for the usage\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  msspc::TranslateOptions options;
  std::string output_dir, dependency_file;
  bool dump_blocks = false;
  msspc::EmitOptions emit_options;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "--") {
      for (++i; i < argc; ++i) options.compiler_flags.push_back(argv[i]);
    } else if (arg == "-o" || arg == "-p" || arg == "--root" || arg == "--dependency-file") {
      const char* given = value();
      if (!given) return usageError("option " + arg + " needs a value");
      (arg == "-o" ? output_dir : arg == "-p" ? options.build_dir : arg == "--root" ? options.root : dependency_file) =
          given;
    } else if (arg == "--dump-blocks") {
      dump_blocks = true;
    } else if (arg == "--no-line-directives") {
      emit_options.line_directives = false;
    } else if (!arg.empty() && arg[0] == '-') {
      return usageError("unknown option '" + arg + "'");
    } else if (options.source.empty()) {
      options.source = arg;
    } else {
      return usageError("more than one program given ('" + options.source + "' and '" + arg +
                        "'); pass the other files of the program to the build, not to msspc");
    }
  }
  if (options.source.empty()) return usageError("no program given");
  if (output_dir.empty() && !dump_blocks) return usageError("no output folder given (-o OUTDIR)");
  if (output_dir.empty() && !dependency_file.empty())
    return usageError("--dependency-file names what -o writes; give -o OUTDIR too");
  struct stat info;
  if (stat(options.source.c_str(), &info) != 0)
    return usageError("cannot read '" + options.source + "'");
  // A folder or a device would reach Clang as a linker input; a pipe would be waited on forever.
  if (!S_ISREG(info.st_mode))
    return usageError("'" + options.source + "' is " + (S_ISDIR(info.st_mode) ? "a folder" : "not a regular file") +
                      ": give the annotated C++ file");

  std::optional<msspc::ProgramModel> model = msspc::analyzeProgram(options);
  if (!model) return 1;
  if (dump_blocks) std::cout << msspc::dumpBlocks(*model);
  if (output_dir.empty()) return 0;
  if (stat(output_dir.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
    return usageError("output folder '" + output_dir + "' does not exist");
  msspc::GeneratedFiles files = msspc::emitProgram(*model, emit_options);
  const std::string master_path = output_dir + "/" + files.master.name;
  // The dependency file is renamed last, so a build never sees it newer than what it describes.
  std::vector<msspc::OutputFile> outputs = {{"the tables header", output_dir + "/" + files.tables.name, files.tables.text},
                                            {"the master", master_path, files.master.text},
                                            {"the slave", output_dir + "/" + files.slave.name, files.slave.text}};
  if (!dependency_file.empty())
    outputs.push_back({"--dependency-file", dependency_file, msspc::dependencyFile(*model, master_path)});
  const std::string refused = msspc::whyNotWritable(outputs, *model);
  if (!refused.empty()) {
    std::cerr << "msspc: error: " << refused << "\n";
    return 2;
  }
  const std::string failed = msspc::writeTogether(outputs);
  if (!failed.empty()) {
    std::cerr << "msspc: error: " << failed << "\n";
    return 1;
  }
  return 0;
}
