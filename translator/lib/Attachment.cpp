// Attaches every directive to the declaration or statement whose first token follows the
// pragma line, and checks that it is the kind the directive annotates.
#include "Analysis.h"

#include "clang/AST/RecursiveASTVisitor.h"
#include "clang/AST/StmtCXX.h"

namespace msspc {
namespace {

using LocationKey = unsigned;  // raw encoding of an expansion location

/// Calls `visit` on the statements directly nested in `statement` at statement level:
/// compound members, branch and loop bodies, labelled statements. Never expressions.
template <typename Visit>
void forEachNestedStatement(const clang::Stmt* statement, Visit visit) {
  if (!statement) return;
  auto nest = [&](const clang::Stmt* child) {
    if (child) visit(child);
  };
  if (auto* compound = llvm::dyn_cast<clang::CompoundStmt>(statement)) {
    for (const clang::Stmt* child : compound->body()) nest(child);
  } else if (auto* branch = llvm::dyn_cast<clang::IfStmt>(statement)) {
    nest(branch->getThen());
    nest(branch->getElse());
  } else if (auto* loop = llvm::dyn_cast<clang::ForStmt>(statement)) {
    nest(loop->getBody());
  } else if (auto* loop = llvm::dyn_cast<clang::WhileStmt>(statement)) {
    nest(loop->getBody());
  } else if (auto* loop = llvm::dyn_cast<clang::DoStmt>(statement)) {
    nest(loop->getBody());
  } else if (auto* loop = llvm::dyn_cast<clang::CXXForRangeStmt>(statement)) {
    nest(loop->getBody());
  } else if (auto* selection = llvm::dyn_cast<clang::SwitchStmt>(statement)) {
    nest(selection->getBody());
  } else if (auto* label = llvm::dyn_cast<clang::SwitchCase>(statement)) {
    nest(label->getSubStmt());
  } else if (auto* label = llvm::dyn_cast<clang::LabelStmt>(statement)) {
    nest(label->getSubStmt());
  } else if (auto* attributed = llvm::dyn_cast<clang::AttributedStmt>(statement)) {
    nest(attributed->getSubStmt());
  } else if (auto* guarded = llvm::dyn_cast<clang::CXXTryStmt>(statement)) {
    nest(guarded->getTryBlock());
  }
}

/// Every declaration and statement-level statement of the user's code, by the location
/// of its first token.
class StartIndex : public clang::RecursiveASTVisitor<StartIndex> {
 public:
  explicit StartIndex(const ProgramContext& context) : context_(context) {}

  bool shouldVisitTemplateInstantiations() const { return false; }

  bool VisitDecl(clang::Decl* declaration) {
    if (!context_.inUserCode(declaration->getLocation())) return true;
    declarations_.emplace(key(declaration->getBeginLoc()), declaration);
    if (auto* function = llvm::dyn_cast<clang::FunctionDecl>(declaration))
      if (function->doesThisDeclarationHaveABody()) indexStatements(function->getBody(), function);
    return true;
  }

  std::vector<const clang::Decl*> declarationsAt(clang::SourceLocation where) const {
    std::vector<const clang::Decl*> found;
    auto range = declarations_.equal_range(key(where));
    for (auto it = range.first; it != range.second; ++it) found.push_back(it->second);
    return found;
  }

  struct PlacedStatement {
    const clang::Stmt* statement = nullptr;
    const clang::FunctionDecl* function = nullptr;
  };
  PlacedStatement statementAt(clang::SourceLocation where) const {
    auto it = statements_.find(key(where));
    return it == statements_.end() ? PlacedStatement{} : it->second;
  }

 private:
  void indexStatements(const clang::Stmt* body, const clang::FunctionDecl* function) {
    forEachNestedStatement(body, [&](const clang::Stmt* statement) {
      // The outermost statement wins: `{ ... }` and its first member start apart anyway.
      statements_.emplace(key(statement->getBeginLoc()), PlacedStatement{statement, function});
      indexStatements(statement, function);
    });
  }

  LocationKey key(clang::SourceLocation where) const {
    return context_.sources().getExpansionLoc(where).getRawEncoding();
  }

  const ProgramContext& context_;
  std::multimap<LocationKey, const clang::Decl*> declarations_;
  std::map<LocationKey, PlacedStatement> statements_;
};

template <typename T>
const T* findAmong(const std::vector<const clang::Decl*>& declarations) {
  for (const clang::Decl* declaration : declarations)
    if (auto* found = llvm::dyn_cast<T>(declaration)) return found;
  return nullptr;
}

class Attacher {
 public:
  Attacher(ProgramContext& context, const StartIndex& index)
      : context_(context), index_(index), reporter_(context.reporter) {}

  void attachDeclarationDirective(const Directive& directive) {
    std::string spelled = std::string("'#pragma mssp ") + directiveSpelling(directive.kind) + "'";
    if (!directive.target.isValid()) {
      reporter_.error(directive.loc, spelled + " attaches to nothing: it must be followed by " +
                                         expectedDeclaration(directive.kind));
      return;
    }
    std::vector<const clang::Decl*> here = index_.declarationsAt(directive.target);
    switch (directive.kind) {
      case Directive::State: attachState(directive, findAmong<clang::CXXRecordDecl>(here)); break;
      case Directive::Program: attachProgram(directive, findAmong<clang::FunctionDecl>(here)); break;
      case Directive::Cached:
      case Directive::Pure: attachFunctionProperty(directive, findAmong<clang::FunctionDecl>(here)); break;
      default: break;
    }
  }

  void attachStatementDirective(const Directive& directive) {
    std::string spelled = std::string("'#pragma mssp ") + directiveSpelling(directive.kind) + "'";
    std::string expected = directive.kind == Directive::Block
                               ? "a statement of the program function"
                           : directive.kind == Directive::ParallelFor
                               ? "a for loop 'for (int i = A; i < B; ++i)' of the program function"
                               : "a for or while loop of the program function";
    if (!directive.target.isValid()) {
      reporter_.error(directive.loc, spelled + " attaches to nothing: it must be followed by " + expected);
      return;
    }
    StartIndex::PlacedStatement placed = index_.statementAt(directive.target);
    if (!placed.statement) {
      reporter_.error(directive.target, spelled + " attaches to nothing: the next line must begin " +
                                            expected);
      reporter_.note(directive.loc, "directive is here");
      return;
    }
    if (!context_.program ||
        placed.function->getCanonicalDecl() != context_.program->getCanonicalDecl()) {
      reporter_.error(directive.target,
                      spelled + " annotates a statement outside the program function; blocks "
                                "live in the function marked '#pragma mssp program': move the "
                                "statement there or call this function from a block");
      return;
    }
    const clang::Stmt* statement = placed.statement;
    bool right_kind = true;
    if (llvm::isa<clang::DeclStmt>(statement) || llvm::isa<clang::NullStmt>(statement) ||
        llvm::isa<clang::SwitchCase>(statement))
      right_kind = false;
    if (directive.kind == Directive::ParallelFor && !llvm::isa<clang::ForStmt>(statement))
      right_kind = false;
    if (directive.kind == Directive::SequentialFor && !llvm::isa<clang::ForStmt>(statement) &&
        !llvm::isa<clang::WhileStmt>(statement))
      right_kind = false;
    if (!right_kind) {
      reporter_.error(directive.target, spelled + " must annotate " + expected + ", not a " +
                                            describe(statement) + fixFor(directive.kind, statement));
      return;
    }
    context_.block_directives[statement] = &directive;
  }

 private:
  static std::string expectedDeclaration(Directive::Kind kind) {
    switch (kind) {
      case Directive::State: return "the definition of the state struct ('struct Name { ... };')";
      case Directive::Program: return "the definition of the program function ('void name(State& s) { ... }')";
      default: return "a function declaration or definition";
    }
  }

  static std::string describe(const clang::Stmt* statement) {
    if (llvm::isa<clang::DeclStmt>(statement)) return "declaration";
    if (llvm::isa<clang::NullStmt>(statement)) return "empty statement";
    if (llvm::isa<clang::WhileStmt>(statement)) return "while loop";
    if (llvm::isa<clang::DoStmt>(statement)) return "do loop";
    if (llvm::isa<clang::ForStmt>(statement)) return "for loop";
    if (llvm::isa<clang::CXXForRangeStmt>(statement)) return "range-based for loop";
    if (llvm::isa<clang::IfStmt>(statement)) return "if statement";
    if (llvm::isa<clang::CompoundStmt>(statement)) return "compound statement";
    if (llvm::isa<clang::SwitchCase>(statement)) return "case label";
    return "statement";
  }

  static std::string fixFor(Directive::Kind kind, const clang::Stmt* statement) {
    if (llvm::isa<clang::SwitchCase>(statement))
      return ": put the directive on the line after the label, before the statement it marks";
    if (kind != Directive::Block && llvm::isa<clang::CXXForRangeStmt>(statement))
      return ": count an index, 'for (std::size_t i = 0; i < s.v.size(); ++i)', and use s.v[i] in the body";
    return "";
  }

  void wrongDeclaration(const Directive& directive) {
    reporter_.error(directive.target, std::string("'#pragma mssp ") +
                                          directiveSpelling(directive.kind) + "' must precede " +
                                          expectedDeclaration(directive.kind));
  }

  void attachState(const Directive& directive, const clang::CXXRecordDecl* record) {
    if (!record || !record->isThisDeclarationADefinition() || record->isUnion()) {
      wrongDeclaration(directive);
      return;
    }
    if (context_.state) {
      reporter_.error(directive.target, "a second state struct '" + record->getNameAsString() +
                                            "'; a program has exactly one '#pragma mssp state': "
                                            "make one a member of the other");
      reporter_.note(context_.state_directive->target, "the first state struct is here");
      return;
    }
    context_.state = record;
    context_.state_directive = &directive;
  }

  void attachProgram(const Directive& directive, const clang::FunctionDecl* function) {
    if (!function || !function->doesThisDeclarationHaveABody()) {
      wrongDeclaration(directive);
      return;
    }
    if (context_.program) {
      reporter_.error(directive.target, "a second program function '" + function->getNameAsString() +
                                            "'; a program has exactly one '#pragma mssp program'");
      reporter_.note(context_.program->getLocation(), "the first program function is here");
      return;
    }
    context_.program = function;
    context_.program_directive = &directive;
  }

  void attachFunctionProperty(const Directive& directive, const clang::FunctionDecl* function) {
    if (!function) {
      wrongDeclaration(directive);
      return;
    }
    const clang::FunctionDecl* canonical = function->getCanonicalDecl();
    if (directive.kind == Directive::Pure) {
      context_.pure.insert(canonical);
      return;
    }
    context_.cached[canonical] = &directive;
  }

 private:
  ProgramContext& context_;
  const StartIndex& index_;
  Reporter& reporter_;
};

/// `void name(State& s)`: one parameter, a non-const reference to the state struct.
bool checkProgramSignature(ProgramContext& context) {
  const clang::FunctionDecl* program = context.program;
  const clang::ParmVarDecl* parameter =
      program->getNumParams() == 1 ? program->getParamDecl(0) : nullptr;
  bool ok = parameter && parameter->getType()->isLValueReferenceType();
  if (ok) {
    clang::QualType referred = parameter->getType()->getPointeeType();
    ok = !referred.isConstQualified() && referred->getAsCXXRecordDecl() &&
         referred->getAsCXXRecordDecl()->getCanonicalDecl() == context.state->getCanonicalDecl();
  }
  if (!ok) {
    context.reporter.error(program->getLocation(),
                           "the program function must take exactly one parameter, a reference "
                           "to the state: write 'void " + program->getNameAsString() + "(" +
                               context.state->getNameAsString() + "& s)'");
    return false;
  }
  if (parameter->getName().empty()) {
    context.reporter.error(parameter->getLocation(), "the program function's state parameter needs a name");
    return false;
  }
  context.state_parameter = parameter;
  return true;
}

}  // namespace

bool attachDirectives(ProgramContext& context, const std::vector<Directive>& directives) {
  StartIndex index(context);
  index.TraverseDecl(context.ast.getTranslationUnitDecl());
  Attacher attacher(context, index);
  for (const Directive& directive : directives)
    if (directive.kind == Directive::State || directive.kind == Directive::Program ||
        directive.kind == Directive::Cached || directive.kind == Directive::Pure)
      attacher.attachDeclarationDirective(directive);
  for (const Directive& directive : directives)
    if (directive.kind == Directive::Block || directive.kind == Directive::ParallelFor ||
        directive.kind == Directive::SequentialFor)
      attacher.attachStatementDirective(directive);
  if (context.reporter.failed()) return false;

  clang::SourceLocation file_start =
      context.sources().getLocForStartOfFile(context.sources().getMainFileID());
  if (!context.state) {
    context.reporter.error(file_start, "no state struct: mark the struct that blocks share with "
                                       "'#pragma mssp state' on the line before it");
    return false;
  }
  if (!context.program) {
    context.reporter.error(file_start, "no program function: mark the function to parallelize "
                                       "with '#pragma mssp program' on the line before it");
    return false;
  }
  if (!context.sources().isInMainFile(context.sources().getExpansionLoc(context.program->getLocation()))) {
    context.reporter.error(context.program->getLocation(),
                           "the program function must be defined in the file msspc translates");
    return false;
  }
  return checkProgramSignature(context);
}

}  // namespace msspc
