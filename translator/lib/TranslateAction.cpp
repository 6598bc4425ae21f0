// Runs Clang on the annotated file with the mssp pragma handler installed, then the
// analysis stages over the AST, filling in a ProgramModel.
#include "Analysis.h"
#include "Directive.h"
#include "Reporter.h"
#include "msspc/Translator.h"

#include "clang/AST/ASTConsumer.h"
#include "clang/Frontend/CompilerInstance.h"
#include "clang/Frontend/FrontendAction.h"
#include "clang/Frontend/Utils.h"
#include "clang/Tooling/CompilationDatabase.h"
#include "clang/Tooling/Tooling.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/Path.h"
#include "llvm/Support/raw_ostream.h"

#ifndef MSSPC_CLANG_RESOURCE_DIR
#error "MSSPC_CLANG_RESOURCE_DIR must name clang's resource directory (builtin headers)"
#endif

namespace msspc {
namespace {

// Every file the preprocessor enters, system headers included (as -MD does): a build that
// reads the dependency file translates again when any of them changes.
class InputFiles : public clang::DependencyCollector {
 public:
  bool needSystemDependencies() override { return true; }
};

class AnalysisConsumer : public clang::ASTConsumer {
 public:
  AnalysisConsumer(clang::CompilerInstance& compiler, std::vector<Directive>& directives, Reporter& reporter,
                   const InputFiles& inputs, const TranslateOptions& options, std::optional<ProgramModel>& result)
      : compiler_(compiler), directives_(directives), reporter_(reporter), inputs_(inputs), options_(options),
        result_(result) {}

  void HandleTranslationUnit(clang::ASTContext& ast) override {
    if (compiler_.getDiagnostics().hasErrorOccurred()) return;  // clang has said why
    ProgramModel model;
    const clang::SourceManager& sources = ast.getSourceManager();
    model.source_text = std::string(sources.getBufferData(sources.getMainFileID()));
    ProgramContext context(ast, reporter_, options_.root, model);
    const clang::FileEntry* file = sources.getFileEntryForID(sources.getMainFileID());
    model.source_file = context.places.relativePath(file->getName());
    model.stem = std::string(llvm::sys::path::stem(file->getName()));
    for (llvm::StringRef input : inputs_.getDependencies()) {
      llvm::SmallString<256> path(input);
      compiler_.getFileManager().makeAbsolutePath(path);  // against the compile command's folder
      model.input_files.push_back(std::string(path.str()));
    }
    if (!attachDirectives(context, directives_) || !analyzeState(context) || !lowerProgram(context) ||
        !rejectHiddenState(context))
      return;
    model.program_function = context.program->getNameAsString();
    model.state_parameter = context.state_parameter->getNameAsString();
    model.program_place = context.places.place(context.program_directive->hash);
    planSourceEdits(context, directives_);
    if (reporter_.failed()) return;
    result_ = std::move(model);
  }

 private:
  clang::CompilerInstance& compiler_;
  std::vector<Directive>& directives_;
  Reporter& reporter_;
  const InputFiles& inputs_;
  const TranslateOptions& options_;
  std::optional<ProgramModel>& result_;
};

class AnalysisAction : public clang::ASTFrontendAction {
 public:
  AnalysisAction(const TranslateOptions& options, std::optional<ProgramModel>& result)
      : options_(options), result_(result) {}

  bool BeginSourceFileAction(clang::CompilerInstance& compiler) override {
    reporter_ = std::make_unique<Reporter>(compiler.getDiagnostics());
    installPragmaHandler(compiler.getPreprocessor(), directives_, *reporter_);
    inputs_.attachToPreprocessor(compiler.getPreprocessor());  // before the main file is entered
    return true;
  }

  std::unique_ptr<clang::ASTConsumer> CreateASTConsumer(clang::CompilerInstance& compiler,
                                                        llvm::StringRef) override {
    return std::make_unique<AnalysisConsumer>(compiler, directives_, *reporter_, inputs_, options_, result_);
  }

 private:
  const TranslateOptions& options_;
  std::optional<ProgramModel>& result_;
  std::vector<Directive> directives_;
  std::unique_ptr<Reporter> reporter_;
  InputFiles inputs_;
};

class AnalysisActionFactory : public clang::tooling::FrontendActionFactory {
 public:
  AnalysisActionFactory(const TranslateOptions& options, std::optional<ProgramModel>& result)
      : options_(options), result_(result) {}
  std::unique_ptr<clang::FrontendAction> create() override {
    return std::make_unique<AnalysisAction>(options_, result_);
  }

 private:
  const TranslateOptions& options_;
  std::optional<ProgramModel>& result_;
};

std::unique_ptr<clang::tooling::CompilationDatabase> compilationDatabase(const TranslateOptions& options) {
  if (!options.build_dir.empty()) {
    std::string error;
    auto database = clang::tooling::CompilationDatabase::loadFromDirectory(options.build_dir, error);
    if (!database) llvm::errs() << "msspc: error: " << error << "\n";
    return database;
  }
  return std::make_unique<clang::tooling::FixedCompilationDatabase>(".", options.compiler_flags);
}

}  // namespace

std::optional<ProgramModel> analyzeProgram(const TranslateOptions& given) {
  TranslateOptions options = given;
  // Absolute now: ClangTool runs each compile command in its own directory.
  llvm::SmallString<256> root(options.root);
  if (root.empty()) root = llvm::sys::path::parent_path(options.source);
  if (root.empty()) root = ".";
  llvm::sys::fs::make_absolute(root);
  options.root = std::string(root.str());
  std::unique_ptr<clang::tooling::CompilationDatabase> database = compilationDatabase(options);
  if (!database) return std::nullopt;
  clang::tooling::ClangTool tool(*database, {options.source});
  tool.setPrintErrorMessage(false);
  tool.appendArgumentsAdjuster(clang::tooling::getInsertArgumentAdjuster(
      "-resource-dir=" MSSPC_CLANG_RESOURCE_DIR, clang::tooling::ArgumentInsertPosition::END));
  std::optional<ProgramModel> result;
  AnalysisActionFactory factory(options, result);
  if (tool.run(&factory) != 0) return std::nullopt;
  return result;
}

}  // namespace msspc
