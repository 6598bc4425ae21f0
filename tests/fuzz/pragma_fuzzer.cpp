// libFuzzer target: msspc's pragma front end (translator/lib/PragmaHandler.cpp), the lexing of
// a `#pragma mssp` line and its check against the grammar of translator/README.md. The input
// is what follows `#pragma mssp ` in a C++17 file (a newline in it ends the line, so later
// lines are more of the file). Every directive must be read or refused with clang-style
// errors of one line each, at a place in the file:
//   - no crash, no undefined behaviour, no error of several lines or without a place;
//   - the first line is read or refused: never dropped without a word;
//   - a directive that was read, spelled again in the grammar's own form, reads back the same
//     (so what msspc understood is what the line says).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "Directive.h"
#include "Reporter.h"

#include "clang/Basic/Diagnostic.h"
#include "clang/Basic/TargetInfo.h"
#include "clang/Frontend/CompilerInstance.h"
#include "clang/Frontend/CompilerInvocation.h"
#include "clang/Lex/Preprocessor.h"
#include "clang/Lex/PreprocessorOptions.h"
#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/raw_ostream.h"

namespace {

[[noreturn]] void defect(const std::string& what, const std::string& source) {
  llvm::errs() << "pragma_fuzzer: " << what << "\n--- source ---\n" << source << "\n---\n";
  std::abort();
}

// Counts errors and requires each to be one line with a place in the file.
class ErrorChecker : public clang::DiagnosticConsumer {
 public:
  explicit ErrorChecker(const std::string& source) : source_(source) {}
  void HandleDiagnostic(clang::DiagnosticsEngine::Level level, const clang::Diagnostic& info) override {
    clang::DiagnosticConsumer::HandleDiagnostic(level, info);
    if (level < clang::DiagnosticsEngine::Error) return;
    llvm::SmallString<128> message;
    info.FormatDiagnostic(message);
    if (message.str().contains('\n')) defect("an error of several lines: " + message.str().str(), source_);
    if (!info.getLocation().isValid() || !info.hasSourceManager() ||
        !info.getSourceManager().isInMainFile(info.getLocation()))
      defect("an error without a place in the file: " + message.str().str(), source_);
    ++errors;
  }
  int errors = 0;

 private:
  const std::string& source_;
};

struct Parsed {
  std::vector<msspc::Directive> directives;
  int errors = 0;
};

// msspc's language (C++17) and this machine's target, made once: most of a run's time otherwise.
struct Language {
  Language() {
    clang::DiagnosticsEngine diagnostics(new clang::DiagnosticIDs, new clang::DiagnosticOptions,
                                         new clang::IgnoringDiagConsumer);
    const char* arguments[] = {"-std=c++17", "-fsyntax-only", "-w", "fuzz.cpp"};
    clang::CompilerInvocation::CreateFromArgs(*invocation, arguments, diagnostics);
    // The directive's tokens are read unexpanded: the predefined macros do not matter.
    invocation->getPreprocessorOpts().UsePredefines = false;
    target = clang::TargetInfo::CreateTargetInfo(diagnostics, invocation->TargetOpts);
  }
  std::shared_ptr<clang::CompilerInvocation> invocation = std::make_shared<clang::CompilerInvocation>();
  llvm::IntrusiveRefCntPtr<clang::TargetInfo> target;
};

// Preprocesses `source` as msspc does, with the mssp pragma handler installed.
Parsed preprocess(const std::string& source) {
  static const Language language;
  auto checker = std::make_unique<ErrorChecker>(source);
  ErrorChecker& errors = *checker;
  clang::CompilerInstance compiler;
  compiler.createDiagnostics(checker.release(), /*ShouldOwnClient=*/true);
  compiler.setInvocation(language.invocation);
  compiler.setTarget(language.target.get());
  compiler.createFileManager();
  compiler.createSourceManager(compiler.getFileManager());
  compiler.getSourceManager().setMainFileID(
      compiler.getSourceManager().createFileID(llvm::MemoryBuffer::getMemBufferCopy(source, "fuzz.cpp")));
  compiler.createPreprocessor(clang::TU_Complete);
  clang::Preprocessor& preprocessor = compiler.getPreprocessor();
  Parsed parsed;
  msspc::Reporter reporter(compiler.getDiagnostics());
  msspc::installPragmaHandler(preprocessor, parsed.directives, reporter);
  preprocessor.EnterMainSourceFile();
  clang::Token token;
  do preprocessor.Lex(token);
  while (token.isNot(clang::tok::eof));
  preprocessor.EndSourceFile();
  parsed.errors = errors.errors;
  return parsed;
}

std::string names(const std::vector<msspc::NameRef>& list) {
  std::string out;
  for (const msspc::NameRef& name : list) out += (out.empty() ? "" : ", ") + name.name;
  return out;
}

// The directive as the grammar writes it: `#pragma mssp KIND [NAME] [clauses]`.
std::string spelled(const msspc::Directive& d) {
  std::string out = std::string("#pragma mssp ") + msspc::directiveSpelling(d.kind);
  if (!d.name.name.empty()) out += " " + d.name.name;
  if (d.kind == msspc::Directive::Cached) out += "(" + names(d.cached_fields) + ")";
  if (!d.scratch.empty()) out += " scratch(" + names(d.scratch) + ")";
  if (d.chunk != 0) out += " chunk(" + std::to_string(d.chunk) + ")";
  for (const msspc::ReduceName& r : d.reduce)
    out += std::string(" reduce(") + mssp::spelling(r.op) + ": " + r.name + ")";
  if (!d.speculate.empty()) {
    std::string list;
    for (const msspc::SpeculateClause& s : d.speculate)
      list += (list.empty() ? "" : ", ") + s.field.name + ": " + mssp::spelling(s.predictor);
    out += " speculate(" + list + ")";
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "#pragma mssp " + std::string(reinterpret_cast<const char*>(data), size) + "\n";
  const Parsed parsed = preprocess(source);
  if (parsed.errors == 0 && parsed.directives.empty()) defect("a directive neither read nor refused", source);
  for (const msspc::Directive& directive : parsed.directives) {
    const std::string again = spelled(directive) + "\n";
    const Parsed reread = preprocess(again);
    if (reread.errors != 0 || reread.directives.size() != 1 || spelled(reread.directives.front()) + "\n" != again)
      defect("read as '" + spelled(directive) + "', which does not read back the same", source);
  }
  return 0;
}
