// How the master and the slave change their copies of the annotated file: the pragmas
// become comments, the program function's body (master) or the functions that reach it
// (slave) are replaced, main is renamed (master), cached functions get their wrappers.
#include "Analysis.h"

#include "clang/AST/RecursiveASTVisitor.h"
#include "clang/Lex/Lexer.h"

#include <algorithm>

namespace msspc {
namespace {

/// The functions a statement names: called, taken by address, constructed.
class NamedFunctions : public clang::RecursiveASTVisitor<NamedFunctions> {
 public:
  bool VisitDeclRefExpr(clang::DeclRefExpr* reference) {
    add(reference->getDecl());
    return true;
  }
  bool VisitMemberExpr(clang::MemberExpr* member) {
    add(member->getMemberDecl());
    return true;
  }
  bool VisitCXXConstructExpr(clang::CXXConstructExpr* construct) {
    add(construct->getConstructor());
    return true;
  }
  std::set<const clang::FunctionDecl*> found;

 private:
  void add(const clang::Decl* declaration) {
    if (auto* function = llvm::dyn_cast_or_null<clang::FunctionDecl>(declaration)) found.insert(function->getCanonicalDecl());
  }
};

std::set<const clang::FunctionDecl*> namedBy(const clang::Stmt* statement) {
  NamedFunctions names;
  names.TraverseStmt(const_cast<clang::Stmt*>(statement));
  return names.found;
}

/// What the slave's copy of the annotated file leaves out: main and the definitions that
/// name it (the slave has its own), then the file-local functions nothing it keeps names
/// any more (they would be unused). The program function stays, emptied by the emitter, so
/// that code of other files that calls it still links.
class SlaveRemovals : public clang::RecursiveASTVisitor<SlaveRemovals> {
 public:
  explicit SlaveRemovals(const ProgramContext& context) : context_(context) {}
  bool shouldVisitTemplateInstantiations() const { return false; }

  bool VisitFunctionDecl(clang::FunctionDecl* function) {
    if (!function->doesThisDeclarationHaveABody() || !inMainFile(function)) return true;
    // The slave's program function is a body that throws: what the real one names is not kept.
    bool program = function->getCanonicalDecl() == context_.program->getCanonicalDecl();
    definitions_.push_back({function, program ? std::set<const clang::FunctionDecl*>() : namedBy(function->getBody())});
    return true;
  }
  bool VisitVarDecl(clang::VarDecl* variable) {
    if (variable->hasGlobalStorage() && !variable->isStaticLocal() && variable->getInit() && inMainFile(variable))
      for (const clang::FunctionDecl* function : namedBy(variable->getInit())) roots_.insert(function);
    return true;
  }

  /// The removals grow from main and the callers of the program function (master-only: on a
  /// slave the call would throw) by two rules until nothing changes: a definition that names a
  /// removed function goes, and so does a file-local function no kept definition names. A
  /// worklist over who names whom applies them in time linear in the calls (re-scanning every
  /// definition for every removal took 78 % of msspc's time on a 1.4 MB file).
  std::vector<const clang::FunctionDecl*> compute(const std::vector<const clang::Stmt*>& blocks) {
    for (const clang::Stmt* block : blocks)
      for (const clang::FunctionDecl* function : namedBy(block)) roots_.insert(function);
    std::map<const clang::FunctionDecl*, const Definition*> definition_of;  // canonical -> its definition
    std::map<const clang::FunctionDecl*, std::vector<const Definition*>> named_in;  // canonical -> who names it
    std::map<const clang::FunctionDecl*, int> kept_users;  // other kept definitions naming it
    for (const Definition& definition : definitions_) {
      const clang::FunctionDecl* canonical = definition.function->getCanonicalDecl();
      definition_of[canonical] = &definition;
      for (const clang::FunctionDecl* named : definition.names) {
        if (named == canonical) continue;  // recursion does not keep a function
        named_in[named].push_back(&definition);
        ++kept_users[named];
      }
    }
    std::set<const clang::FunctionDecl*> removed;
    std::vector<const clang::FunctionDecl*> to_remove;
    auto remove = [&](const clang::FunctionDecl* canonical) {
      if (removed.insert(canonical).second) to_remove.push_back(canonical);
    };
    for (const Definition* caller : named_in[context_.program->getCanonicalDecl()])
      remove(caller->function->getCanonicalDecl());
    for (const Definition& definition : definitions_) {
      const clang::FunctionDecl* canonical = definition.function->getCanonicalDecl();
      if (definition.function->isMain() || (kept_users[canonical] == 0 && fileLocalCandidate(definition))) remove(canonical);
    }
    while (!to_remove.empty()) {
      const clang::FunctionDecl* gone = to_remove.back();
      to_remove.pop_back();
      for (const Definition* user : named_in[gone]) remove(user->function->getCanonicalDecl());
      auto definition = definition_of.find(gone);
      if (definition == definition_of.end()) continue;
      for (const clang::FunctionDecl* named : definition->second->names) {
        if (named == gone) continue;
        auto named_definition = definition_of.find(named);
        if (--kept_users[named] == 0 && named_definition != definition_of.end() &&
            fileLocalCandidate(*named_definition->second))
          remove(named);
      }
    }
    std::vector<const clang::FunctionDecl*> result;
    for (const Definition& definition : definitions_)
      if (removed.count(definition.function->getCanonicalDecl())) result.push_back(definition.function);
    return result;
  }

 private:
  struct Definition {
    const clang::FunctionDecl* function;
    std::set<const clang::FunctionDecl*> names;
  };

  bool inMainFile(const clang::Decl* declaration) const {
    return context_.sources().isInMainFile(context_.sources().getExpansionLoc(declaration->getLocation()));
  }

  /// A non-member, non-template function with internal linkage that no block or global names:
  /// it goes once no kept definition names it either.
  bool fileLocalCandidate(const Definition& candidate) const {
    const clang::FunctionDecl* function = candidate.function;
    if (function->isExternallyVisible() || llvm::isa<clang::CXXMethodDecl>(function) ||
        function->getDescribedFunctionTemplate() || function->isTemplateInstantiation())
      return false;
    const clang::FunctionDecl* canonical = function->getCanonicalDecl();
    return !roots_.count(canonical) && !context_.cached.count(canonical);
  }

  const ProgramContext& context_;
  std::vector<Definition> definitions_;
  std::set<const clang::FunctionDecl*> roots_;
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
  std::sort(context.model.cached.begin(), context.model.cached.end(),
            [](const CachedFunction& a, const CachedFunction& b) { return a.insert_offset < b.insert_offset; });
}

}  // namespace

void planSourceEdits(ProgramContext& context, const std::vector<Directive>& directives) {
  ProgramModel& model = context.model;
  const clang::SourceManager& sources = context.sources();
  for (const Directive& directive : directives) {
    // A _Pragma from a macro stays: commenting out its expansion site could hide code.
    if (directive.hash.isMacroID() || !sources.isInMainFile(directive.hash)) continue;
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

  SlaveRemovals removals(context);
  removals.TraverseDecl(context.ast.getTranslationUnitDecl());
  std::vector<const clang::Stmt*> blocks;
  for (const auto& [statement, directive] : context.block_directives) blocks.push_back(statement);
  const clang::FunctionDecl* main_function = nullptr;
  for (const clang::FunctionDecl* function : removals.compute(blocks)) {
    if (function->isMain()) main_function = function;
    clang::SourceLocation begin = function->getBeginLoc();
    if (auto* templated = function->getDescribedFunctionTemplate()) begin = templated->getBeginLoc();
    TextRange range = context.textRange(clang::SourceRange(begin, function->getEndLoc()));
    model.slave_removed.push_back(range);
  }
  planCached(context);
  // Without a main here, main is in another file of the program: mssp_add_program compiles
  // those with -Dmain=mssp_user_main and the generated master's main calls it.
  if (!main_function) return;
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
}

}  // namespace msspc
