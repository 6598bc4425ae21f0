// msspc PROGRAM.cpp -o OUTDIR [-p BUILD_DIR] [--root DIR] [--dependency-file FILE] [--dump-blocks]
//       [--no-line-directives] [-- COMPILER_FLAGS]
// The thin command line over msspc_lib (llvm::cl): read the options, analyze, write or print.
#include "msspc/Translator.h"

#include "llvm/Support/CommandLine.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/raw_ostream.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace cl = llvm::cl;

namespace {

cl::OptionCategory msspc_options("msspc options");

cl::list<std::string> programs(cl::Positional, cl::desc("<PROGRAM.cpp>"), cl::cat(msspc_options));
cl::opt<std::string> output_dir("o", cl::value_desc("OUTDIR"), cl::cat(msspc_options),
                                cl::desc("write OUTDIR/<stem>_master.cpp, OUTDIR/<stem>_slave.cpp and "
                                         "OUTDIR/<stem>_tables.h (the folder must exist)"));
cl::opt<std::string> build_dir("p", cl::value_desc("BUILD_DIR"), cl::cat(msspc_options),
                               cl::desc("read the compiler flags from BUILD_DIR/compile_commands.json"));
cl::opt<std::string> root("root", cl::value_desc("DIR"), cl::cat(msspc_options),
                          cl::desc("paths in generated comments and #line directives are relative to DIR "
                                   "(default: PROGRAM's folder)"));
cl::opt<std::string> dependency_file("dependency-file", cl::value_desc("FILE"), cl::cat(msspc_options),
                                     cl::desc("also write FILE, in Make syntax: the master's path, then PROGRAM "
                                              "and every file it includes (for a build's DEPFILE)"));
cl::opt<bool> dump_blocks("dump-blocks", cl::cat(msspc_options),
                          cl::desc("print the analysis (fields, blocks, accesses, dependencies, branches) as JSON"));
cl::opt<bool> no_line_directives("no-line-directives", cl::cat(msspc_options),
                                 cl::desc("write no #line directives (by default they name the annotated file "
                                          "for its code, so compiler errors and debuggers land there)"));
cl::extrahelp flags_help(
    "\n  -- FLAGS                   compiler flags to parse PROGRAM with, e.g. -- -std=c++17 -Iinclude\n"
    "\nOn any error msspc prints it in clang's format, writes nothing and exits with status 1\n"
    "(2 for a bad command line).\n");

const char* const kOverview =
    "msspc translates a C++17 program annotated with '#pragma mssp' into a master and a slave\n"
    "program that call the MPI speculation runtime libmssp (see translator/README.md).\n";

int usageError(const std::string& message) {
  llvm::errs() << "msspc: error: " << message << "\nrun 'msspc --help' for the usage\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  msspc::TranslateOptions options;
  // What follows `--` is the compiler's, as for clang's tools; llvm::cl reads what precedes it.
  char** flags = std::find_if(argv + 1, argv + argc, [](const char* arg) { return std::strcmp(arg, "--") == 0; });
  if (flags != argv + argc) options.compiler_flags.assign(flags + 1, argv + argc);
  cl::HideUnrelatedOptions(msspc_options);
  std::string errors;
  llvm::raw_string_ostream error_stream(errors);
  if (!cl::ParseCommandLineOptions(static_cast<int>(flags - argv), argv, kOverview, &error_stream)) {
    llvm::errs() << error_stream.str();
    return 2;
  }
  if (programs.empty()) return usageError("no program given");
  if (programs.size() > 1)
    return usageError("more than one program given ('" + programs[0] + "' and '" + programs[1] +
                      "'); pass the other files of the program to the build, not to msspc");
  options.source = programs[0];
  options.build_dir = build_dir;
  options.root = root;
  if (output_dir.empty() && !dump_blocks) return usageError("no output folder given (-o OUTDIR)");
  if (output_dir.empty() && !dependency_file.empty())
    return usageError("--dependency-file names what -o writes; give -o OUTDIR too");
  llvm::sys::fs::file_status source_status;
  if (llvm::sys::fs::status(options.source, source_status)) return usageError("cannot read '" + options.source + "'");
  // A folder or a device would reach Clang as a linker input; a pipe would be waited on forever.
  if (!llvm::sys::fs::is_regular_file(source_status))
    return usageError("'" + options.source + "' is " +
                      (llvm::sys::fs::is_directory(source_status) ? "a folder" : "not a regular file") +
                      ": give the annotated C++ file");

  std::optional<msspc::ProgramModel> model = msspc::analyzeProgram(options);
  if (!model) return 1;
  if (dump_blocks) llvm::outs() << msspc::dumpBlocks(*model);
  if (output_dir.empty()) return 0;
  if (!llvm::sys::fs::is_directory(output_dir.getValue()))
    return usageError("output folder '" + output_dir + "' does not exist");
  msspc::EmitOptions emit_options;
  emit_options.line_directives = !no_line_directives;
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
    llvm::errs() << "msspc: error: " << refused << "\n";
    return 2;
  }
  const std::string failed = msspc::writeTogether(outputs);
  if (!failed.empty()) {
    llvm::errs() << "msspc: error: " << failed << "\n";
    return 1;
  }
  return 0;
}
