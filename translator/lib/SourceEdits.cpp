// How the master and the slave change their copies of the annotated file: the pragmas
// become comments, the program function's body (master) or the functions that reach it
// (slave) are replaced, main is renamed (master), cached functions get their wrappers.
#include "Analysis.h"

#include "clang/AST/RecursiveASTVisitor.h"
#include "clang/Lex/Lexer.h"

namespace msspc {
namespace {

/// Definitions in the annotated file that call or name the program function or main,
/// directly or through each other: the slave has neither, so it drops them.
class ReachingDefinitions : public clang::RecursiveASTVisitor<ReachingDefinitions> {
 public:
  explicit ReachingDefinitions(const ProgramContext& context) : context_(context) {}
  bool shouldVisitTemplateInstantiations() const { return false; }

  bool VisitFunctionDecl(clang::FunctionDecl* function) {
    if (function->doesThisDeclarationHaveABody() &&
        context_.sources().isInMainFile(context_.sources().getExpansionLoc(function->getLocation())))
      definitions_.push_back(function);
    return true;
  }

  std::set<const clang::FunctionDecl*> compute() {
    std::set<const clang::FunctionDecl*> removed;
    for (const clang::FunctionDecl* function : definitions_)
      if (function->isMain() || function->getCanonicalDecl() == context_.program->getCanonicalDecl())
        removed.insert(function->getCanonicalDecl());
    for (bool grew = true; grew;) {
      grew = false;
      for (const clang::FunctionDecl* function : definitions_) {
        if (removed.count(function->getCanonicalDecl())) continue;
        if (names(function->getBody(), removed)) {
          removed.insert(function->getCanonicalDecl());
          grew = true;
        }
      }
    }
    std::set<const clang::FunctionDecl*> result;
    for (const clang::FunctionDecl* function : definitions_)
      if (removed.count(function->getCanonicalDecl())) result.insert(function);
    return result;
  }

 private:
  static bool names(const clang::Stmt* body, const std::set<const clang::FunctionDecl*>& functions) {
    class Finder : public clang::RecursiveASTVisitor<Finder> {
     public:
      explicit Finder(const std::set<const clang::FunctionDecl*>& functions) : functions_(functions) {}
      bool VisitDeclRefExpr(clang::DeclRefExpr* reference) {
        auto* function = llvm::dyn_cast<clang::FunctionDecl>(reference->getDecl());
        if (function && functions_.count(function->getCanonicalDecl())) found = true;
        return !found;
      }
      bool found = false;

     private:
      const std::set<const clang::FunctionDecl*>& functions_;
    };
    Finder finder(functions);
    finder.TraverseStmt(const_cast<clang::Stmt*>(body));
    return finder.found;
  }

  const ProgramContext& context_;
  std::vector<const clang::FunctionDecl*> definitions_;
};

unsigned lineStart(const ProgramContext& context, clang::SourceLocation where) {
  const clang::SourceManager& sources = context.sources();
  clang::SourceLocation file_location = sources.getExpansionLoc(where);
  unsigned offset = sources.getFileOffset(file_location);
  llvm::StringRef buffer = sources.getBufferData(sources.getFileID(file_location));
  while (offset > 0 && buffer[offset - 1] != '\n') --offset;
  return offset;
}

void planCached(ProgramContext& context) {
  for (const auto& [canonical, directive] : context.cached) {
    const clang::FunctionDecl* definition = canonical->getDefinition();
    if (!definition || !context.sources().isInMainFile(context.sources().getExpansionLoc(definition->getLocation()))) {
      context.reporter.error(directive->target, "cached function '" + canonical->getNameAsString() +
                                                    "' must be defined in the file msspc translates, so "
                                                    "that msspc can wrap it in the per-node cache");
      continue;
    }
    const clang::ParmVarDecl* parameter = definition->getNumParams() == 1 ? definition->getParamDecl(0) : nullptr;
    clang::QualType type = parameter ? parameter->getType() : clang::QualType();
    bool takes_state = parameter && type->isReferenceType() && type->getPointeeType().isConstQualified() &&
                       type->getPointeeType()->getAsCXXRecordDecl() &&
                       type->getPointeeType()->getAsCXXRecordDecl()->getCanonicalDecl() ==
                           context.state->getCanonicalDecl();
    if (!takes_state) {
      context.reporter.error(definition->getLocation(),
                             "cached function '" + definition->getNameAsString() + "' must take exactly one "
                             "parameter, the state by const reference: 'const T& " +
                                 definition->getNameAsString() + "(const " + context.state->getNameAsString() +
                                 "& s)'");
      continue;
    }
    CachedFunction cached;
    cached.name = definition->getNameAsString();
    cached.place = context.places.place(directive->hash);
    for (const NameRef& name : directive->cached_fields) {
      int field = context.fieldIndex(name.name);
      if (field < 0)
        context.reporter.error(name.loc, "cached() names '" + name.name + "', which is not a field of the state "
                                             "struct '" + context.model.state.type + "'");
      cached.fields.push_back(field);
    }
    const clang::PrintingPolicy& policy = context.ast.getPrintingPolicy();
    cached.parameter = parameter->getName().empty() ? "mssp_state" : parameter->getNameAsString();
    cached.signature = definition->getReturnType().getAsString(policy) + " " + cached.name + "(" +
                       type.getAsString(policy) + " " + cached.parameter + ")";
    TextRange body = context.textRange(definition->getBody()->getSourceRange());
    cached.insert_offset = body.offset + body.length;
    TextEdit rename;
    rename.range = context.textRange(definition->getLocation());
    rename.text = cached.name + "_mssp_build";
    context.model.common_edits.push_back(rename);
    context.model.cached.push_back(std::move(cached));
  }
}

}  // namespace

void planSourceEdits(ProgramContext& context, const std::vector<Directive>& directives) {
  ProgramModel& model = context.model;
  const clang::SourceManager& sources = context.sources();
  for (const Directive& directive : directives) {
    if (!sources.isInMainFile(sources.getExpansionLoc(directive.hash))) continue;
    TextEdit comment;
    comment.range = {sources.getFileOffset(sources.getExpansionLoc(directive.hash)), 0, true};
    comment.text = "// ";
    model.common_edits.push_back(comment);
  }
  model.generated_offset = lineStart(context, context.program_directive->hash);
  model.program_body = context.textRange(context.program->getBody()->getSourceRange());
  clang::QualType state_type = context.state_parameter->getType()->getPointeeType();
  model.state_type_spelling = state_type.getUnqualifiedType().getAsString(context.ast.getPrintingPolicy());
  for (const clang::DeclContext* scope = context.program->getDeclContext(); scope; scope = scope->getParent())
    if (auto* space = llvm::dyn_cast<clang::NamespaceDecl>(scope))
      model.program_namespaces.insert(model.program_namespaces.begin(), space->getNameAsString());

  ReachingDefinitions reaching(context);
  reaching.TraverseDecl(context.ast.getTranslationUnitDecl());
  const clang::FunctionDecl* main_function = nullptr;
  for (const clang::FunctionDecl* function : reaching.compute()) {
    if (function->isMain()) main_function = function;
    clang::SourceLocation begin = function->getBeginLoc();
    if (auto* templated = function->getDescribedFunctionTemplate()) begin = templated->getBeginLoc();
    TextRange range = context.textRange(clang::SourceRange(begin, function->getEndLoc()));
    model.slave_removed.push_back(range);
  }
  if (!main_function) {
    context.reporter.error(context.program->getLocation(),
                           "the file msspc translates must define main(): the translated master starts "
                           "the runtime in main and then runs it as written");
    return;
  }
  model.main_name = context.textRange(main_function->getLocation());
  model.main_takes_arguments = main_function->getNumParams() > 0;
  // main may end without a return; the function it becomes may not.
  auto* body = llvm::dyn_cast<clang::CompoundStmt>(main_function->getBody());
  if (body && (body->body_empty() || !llvm::isa<clang::ReturnStmt>(body->body_back()))) {
    TextEdit add_return;
    add_return.range = {context.sources().getFileOffset(context.sources().getExpansionLoc(body->getRBracLoc())), 0, true};
    add_return.text = "  return 0;  // msspc: main returned 0 implicitly\n";
    model.master_edits.push_back(add_return);
  }
  planCached(context);
}

}  // namespace msspc
