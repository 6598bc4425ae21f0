// One `#pragma mssp ...` line, parsed, with the location of the token it attaches to.
#pragma once

#include "msspc/ProgramModel.h"

#include "clang/Basic/SourceLocation.h"

#include <memory>
#include <string>
#include <vector>

namespace clang {
class Preprocessor;
}

namespace msspc {

class Reporter;

/// A name written in a clause, kept with its location for diagnostics.
struct NameRef {
  std::string name;
  clang::SourceLocation loc;
};

/// A field of a reduce(OP: ...) clause and its operation.
struct ReduceName : NameRef {
  ReduceOp op = ReduceOp::Sum;
};

struct SpeculateClause {
  NameRef field;
  Predictor predictor = Predictor::Last;
};

struct Directive {
  enum Kind { State, Program, Block, ParallelFor, SequentialFor, Cached, Pure } kind = Block;
  clang::SourceLocation hash;    // the `#` that starts the line
  clang::SourceLocation loc;     // the directive word after `mssp`
  clang::SourceLocation target;  // first token after the pragma line; invalid at end of file
  NameRef name;                  // block, parallel_for, sequential_for
  int64_t chunk = 0;
  std::vector<ReduceName> reduce;  // every reduce() clause's fields, in order
  std::vector<SpeculateClause> speculate;
  std::vector<NameRef> cached_fields;
  std::vector<NameRef> scratch;  // program: fields whose rows stay on the slaves
};

const char* directiveSpelling(Directive::Kind kind);

/// Registers the `#pragma mssp` handler on the preprocessor; every well-formed directive
/// is appended to `directives`, every malformed one is reported and dropped.
void installPragmaHandler(clang::Preprocessor& preprocessor,
                          std::vector<Directive>& directives, Reporter& reporter);

}  // namespace msspc
