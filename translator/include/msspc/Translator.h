// msspc as a library: parse and analyze an annotated program, then emit its master and
// slave or describe its blocks. The CLI (tool/msspc.cpp) is a thin layer over these.
#pragma once

#include "msspc/ProgramModel.h"

#include <optional>
#include <string>
#include <vector>

namespace msspc {

struct TranslateOptions {
  std::string source;                       // the annotated file
  std::string root;                         // output names paths relative to it; default: source's folder
  std::string build_dir;                    // a folder with compile_commands.json (-p)
  std::vector<std::string> compiler_flags;  // used when build_dir is empty (after --)
};

/// Parses `options.source` with Clang and analyzes it. Diagnostics go to stderr in clang's
/// format; on any error (the source does not compile, or breaks a rule of the pragma
/// language) the result is empty.
std::optional<ProgramModel> analyzeProgram(const TranslateOptions& options);

struct GeneratedFile {
  std::string name;  // in the output folder
  std::string text;
};

struct GeneratedFiles {
  GeneratedFile master;  // <stem>_master.cpp; with -DMSSP_COMBINED it is the combined program
  GeneratedFile slave;   // <stem>_slave.cpp
  GeneratedFile tables;  // <stem>_tables.h: what both include (codecs, ids, block entries, tables)
};

struct EmitOptions {
  // `#line` directives, so that compilers and debuggers name the annotated file for its code
  // (--no-line-directives turns them off).
  bool line_directives = true;
};

/// The translated programs, calling the runtime API of runtime/include/mssp/.
GeneratedFiles emitProgram(const ProgramModel& model, const EmitOptions& options);

/// A Make-style dependency file (--dependency-file): `target: ` and the model's input files,
/// so a build (Ninja's or CMake's DEPFILE) translates again when one of them changes.
std::string dependencyFile(const ProgramModel& model, const std::string& target);

/// A file msspc writes: what it is (for messages: "the master", "--dependency-file"), where,
/// and its text.
struct OutputFile {
  std::string what;
  std::string path;
  std::string text;
};

/// Why `outputs` cannot be written, "" when they can: one is a file the translation read (the
/// program, a header it included), names the same file as another, is a folder, a device or a
/// pipe, or its folder does not exist. Checked before anything is written.
std::string whyNotWritable(const std::vector<OutputFile>& outputs, const ProgramModel& model);

/// Writes each output to a temporary beside the file it names (through a symbolic link, beside
/// its target), then renames them all into place. On a failure the temporaries are removed,
/// every file is left as it was, and the result says why ("" on success).
std::string writeTogether(const std::vector<OutputFile>& outputs);

/// The analysis as JSON (--dump-blocks): state fields, blocks with their accesses,
/// dependencies between blocks, speculated inputs and the branches the master predicts.
std::string dumpBlocks(const ProgramModel& model);

}  // namespace msspc
