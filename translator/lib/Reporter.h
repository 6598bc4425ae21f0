// Errors and notes in clang's own format (file:line:col: error: ...), through the
// compiler instance's DiagnosticsEngine so they sort with clang's diagnostics.
#pragma once

#include "clang/Basic/Diagnostic.h"
#include "clang/Basic/SourceLocation.h"
#include "llvm/ADT/StringRef.h"

namespace msspc {

class Reporter {
 public:
  explicit Reporter(clang::DiagnosticsEngine& engine) : engine_(engine) {}

  void error(clang::SourceLocation where, llvm::StringRef message) {
    report(clang::DiagnosticsEngine::Error, where, message);
  }
  void warning(clang::SourceLocation where, llvm::StringRef message) {
    report(clang::DiagnosticsEngine::Warning, where, message);
  }
  void note(clang::SourceLocation where, llvm::StringRef message) {
    report(clang::DiagnosticsEngine::Note, where, message);
  }
  bool failed() const { return engine_.hasErrorOccurred(); }

 private:
  void report(clang::DiagnosticsEngine::Level level, clang::SourceLocation where,
              llvm::StringRef message) {
    engine_.Report(where, engine_.getCustomDiagID(level, "%0")) << message;
  }
  clang::DiagnosticsEngine& engine_;
};

}  // namespace msspc
