// Hidden state: what a block reaches besides the state and its own locals. A block runs on
// one slave, possibly again after a squash, and only the state fields it writes travel back,
// so a global it writes, a function-local static it keeps, a library generator or clock it
// reads, or memory it writes through a pointer kept in a global make the cluster run differ
// from the sequential one without a word. Each is refused here, at the place that does it.
//
// The block's statement and every function of this translation unit it reaches (calls,
// constructors, functions it names) are walked once; writes are found by Clang's
// ExprMutationAnalyzer (assignment, ++, non-const member calls, binding to a non-const
// reference or pointer), library calls by the list in HiddenStateFunctions.cpp. Reading a
// const global (a constexpr table, a const double) is not hidden state and is accepted.
#include "Analysis.h"
#include "HiddenStateFunctions.h"

#include "clang/AST/RecursiveASTVisitor.h"
#include "clang/Analysis/Analyses/ExprMutationAnalyzer.h"

#include <algorithm>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace msspc {
namespace {

bool isConstObject(const clang::VarDecl* variable) {
  return variable->getType().getNonReferenceType().isConstQualified();
}

/// A pointer through which something may be written: `T*` with a non-const T.
bool pointsToMutable(clang::QualType type) {
  type = type.getNonReferenceType();
  return type->isPointerType() && !type->getPointeeType().isConstQualified();
}

const clang::CXXRecordDecl* recordOf(const clang::VarDecl* variable) {
  return variable->getType().getNonReferenceType()->getAsCXXRecordDecl();
}

/// "global variable", "namespace-scope variable" or "static data member", as users call them.
std::string globalWord(const clang::VarDecl* variable) {
  if (variable->isStaticDataMember()) return "static data member";
  if (variable->getDeclContext()->getRedeclContext()->isTranslationUnit()) return "global variable";
  return "namespace-scope variable";
}

class HiddenStateChecker {
 public:
  explicit HiddenStateChecker(ProgramContext& context) : context_(context) {}

  /// A non-const global that blocks read and some function of the file writes (main, before
  /// the program function, as a rule): a slave holds the value it was initialised with.
  /// Run after every block, once no block writes a global.
  void rejectReadsOfWrittenGlobals() {
    if (reads_.empty()) return;
    std::vector<const clang::FunctionDecl*> functions = userFunctionDefinitions();
    std::vector<std::unique_ptr<clang::ExprMutationAnalyzer>> writes(functions.size());
    for (const GlobalRead& read : reads_)
      for (size_t i = 0; i < functions.size(); ++i) {
        if (!writes[i]) writes[i] = std::make_unique<clang::ExprMutationAnalyzer>(*functions[i]->getBody(), context_.ast);
        const clang::Stmt* write = writes[i]->findMutation(read.variable);
        if (!write) continue;
        call_sites_ = read.call_sites;
        error(read.where, read.block + " reads " + globalWord(read.variable) + " '" +
                              nameWithoutInlineNamespaces(read.variable) + "', which '" +
                              nameWithoutInlineNamespaces(functions[i]) + "' writes; every node has its own copy "
                              "of it, so a slave holds the value it was initialised with, not the one the "
                              "master gave it: put it in the state (a field of '" + context_.model.state.type +
                              "'), or make it const if it never changes");
        context_.reporter.note(write->getBeginLoc(), "written here");
        break;
      }
    call_sites_.clear();
  }

  void checkBlock(const clang::Stmt* statement, const Directive& directive) {
    block_ = std::string(directiveSpelling(directive.kind)) + " '" + directive.name.name + "'";
    checkStatement(*statement);
  }

 private:
  class Walker : public clang::RecursiveASTVisitor<Walker> {
   public:
    Walker(HiddenStateChecker& checker, clang::ExprMutationAnalyzer& mutations)
        : checker_(checker), mutations_(mutations) {}
    bool shouldVisitLambdaBody() const { return true; }

    bool VisitDeclRefExpr(clang::DeclRefExpr* reference) {
      if (auto* variable = llvm::dyn_cast<clang::VarDecl>(reference->getDecl()))
        checker_.globalUse(reference, variable, mutations_);
      else if (auto* function = llvm::dyn_cast<clang::FunctionDecl>(reference->getDecl()))
        checker_.reach(function, reference->getBeginLoc());
      return true;
    }
    bool VisitMemberExpr(clang::MemberExpr* member) {
      if (auto* method = llvm::dyn_cast<clang::CXXMethodDecl>(member->getMemberDecl()))
        checker_.reach(method, member->getMemberLoc());
      else if (auto* variable = llvm::dyn_cast<clang::VarDecl>(member->getMemberDecl()))
        checker_.globalUse(member, variable, mutations_);  // object.static_member
      return true;
    }
    bool VisitCXXConstructExpr(clang::CXXConstructExpr* construct) {
      checker_.construct(construct);
      return true;
    }
    bool VisitVarDecl(clang::VarDecl* variable) {
      checker_.staticLocal(variable);
      return true;
    }

   private:
    HiddenStateChecker& checker_;
    clang::ExprMutationAnalyzer& mutations_;
  };

  /// Walks `statement` with an analyzer of the writes inside it.
  void checkStatement(const clang::Stmt& statement) {
    clang::ExprMutationAnalyzer mutations(statement, context_.ast);
    Walker walker(*this, mutations);
    walker.TraverseStmt(const_cast<clang::Stmt*>(&statement));
  }

  /// A call of (or a reference to) `function` from the code being walked: a library
  /// function of the list is refused, a function of this translation unit is walked.
  void reach(const clang::FunctionDecl* function, clang::SourceLocation where) {
    if (const HiddenStateFunction* hidden = findHiddenStateFunction(function)) {
      error(where, block_ + " calls '" + nameWithoutInlineNamespaces(function) + "', which " +
                       hiddenStateReason(hidden->kind) + ": " + hiddenStateFix(hidden->kind));
      return;
    }
    // A cached function's builder keeps its result in storage of its own by contract
    // (translator/README.md, `cached`), refilled from the named fields on every node.
    if (context_.cached.count(function->getCanonicalDecl())) return;
    const clang::FunctionDecl* definition = function->getDefinition();
    if (!definition || !definition->hasBody() || !context_.inUserCode(definition->getLocation())) return;
    if (!walked_.insert(definition).second) return;
    call_sites_.push_back(where);
    checkStatement(*definition->getBody());
    // Member initialisers run before the body: in-class defaults too (`T t = now();`).
    if (auto* constructor = llvm::dyn_cast<clang::CXXConstructorDecl>(definition))
      for (const clang::CXXCtorInitializer* initializer : constructor->inits()) {
        const clang::Expr* init = initializer->getInit();
        if (auto* in_class = llvm::dyn_cast_or_null<clang::CXXDefaultInitExpr>(init)) init = in_class->getExpr();
        if (init) checkStatement(*init);
      }
    call_sites_.pop_back();
  }

  void construct(const clang::CXXConstructExpr* construct) {
    const clang::CXXConstructorDecl* constructor = construct->getConstructor();
    if (isNondeterministicGeneratorType(constructor->getParent())) {
      error(construct->getBeginLoc(), block_ + " constructs std::random_device, which reads the node's own "
                                               "entropy source: " +
                                          hiddenStateFix(HiddenStateKind::RandomGenerator));
      return;
    }
    reach(constructor, construct->getBeginLoc());
  }

  /// A function-local static keeps its value on each node from one instance to the next.
  void staticLocal(const clang::VarDecl* variable) {
    if (!variable->isStaticLocal() || isConstObject(variable)) return;
    // The notes show the chain of calls; the error names the function that keeps the static.
    std::string where_kept = call_sites_.empty()      ? block_ + " declares"
                             : call_sites_.size() == 1 ? block_ + " calls '" + enclosingFunctionName(variable) + "', which keeps"
                                                       : block_ + " reaches '" + enclosingFunctionName(variable) + "', which keeps";
    if (isRandomEngineType(recordOf(variable))) {
      error(variable->getLocation(), where_kept + " static random engine '" + variable->getNameAsString() +
                                         "'; every node has its own engine, so each slave draws its own "
                                         "sequence: " + hiddenStateFix(HiddenStateKind::RandomGenerator));
      return;
    }
    error(variable->getLocation(),
          where_kept + " function-local static '" + variable->getNameAsString() +
              "'; a static lives on every node separately and keeps its value from one instance to the "
              "next, so the slave that runs an instance holds another value than the sequential run "
              "would: put it in the state (a field of '" + context_.model.state.type + "')");
  }

  /// A use of `variable` named by `use` (a DeclRefExpr, or a MemberExpr of a static member):
  /// refused when it writes a global of the user's, or writes through a global pointer.
  void globalUse(const clang::Expr* use, const clang::VarDecl* variable, clang::ExprMutationAnalyzer& mutations) {
    if (!variable->hasGlobalStorage() || variable->isStaticLocal()) return;
    // The library's globals (std::cout, stderr, errno) are the business of other rules.
    if (!context_.inUserCode(variable->getLocation())) return;
    const clang::Expr* value = readAsValue(use);
    if (value && pointsToMutable(variable->getType())) {
      if (!writeThroughGlobalPointer(use, value, variable, mutations)) rememberRead(use, variable);
      return;
    }
    if (isConstObject(variable)) return;
    if (value || !mutations.findMutation(use)) {
      rememberRead(use, variable);
      return;
    }
    std::string name = nameWithoutInlineNamespaces(variable);
    if (isRandomEngineType(recordOf(variable))) {
      error(use->getBeginLoc(), block_ + " draws from " + globalWord(variable) + " '" + name +
                                    "', a random engine; every node has its own copy of it, so each slave "
                                    "draws its own sequence: " +
                                    hiddenStateFix(HiddenStateKind::RandomGenerator));
      return;
    }
    error(use->getBeginLoc(), block_ + " writes " + globalWord(variable) + " '" + name +
                                  "'; every node has its own copy of it, so the write stays on the slave that "
                                  "ran the block (and is made again when a squashed instance runs again): "
                                  "put it in the state (a field of '" + context_.model.state.type + "')");
  }

  /// `*p = x`, `p[i] = x`, `p->m = x`, or passing p on as a `T*` to a call, for a global p:
  /// reported, and true.
  bool writeThroughGlobalPointer(const clang::Expr* use, const clang::Expr* value, const clang::VarDecl* pointer,
                                 clang::ExprMutationAnalyzer& mutations) {
    std::string pointer_named = globalWord(pointer) + " '" + nameWithoutInlineNamespaces(pointer) + "', a pointer";
    std::string written;
    const clang::Expr* pointee = pointeeOf(value);
    if (pointee && mutations.findMutation(pointee)) {
      written = " writes through " + pointer_named;
    } else if (const clang::FunctionDecl* callee = calleeTakingMutablePointer(value)) {
      written = " passes " + pointer_named + ", to '" + nameWithoutInlineNamespaces(callee) +
                "', which may write through it";
    } else {
      return false;
    }
    error(use->getBeginLoc(), block_ + written +
                                  "; the memory it points to is the slave's own, so the master and the other "
                                  "slaves never see the write: put the data in the state (a std::vector field "
                                  "of '" + context_.model.state.type + "') and write it there");
    return true;
  }

  /// The first read of each non-const global by a block, with where it was reached from.
  void rememberRead(const clang::Expr* use, const clang::VarDecl* variable) {
    if (!read_globals_.insert(variable).second) return;
    reads_.push_back({use->getBeginLoc(), variable, block_, call_sites_});
  }

  /// `use` when it only gives its value (an lvalue-to-rvalue conversion), else nullptr.
  const clang::Expr* readAsValue(const clang::Expr* use) const {
    const clang::Expr* expression = climbParentheses(use);
    auto* cast = llvm::dyn_cast_or_null<clang::ImplicitCastExpr>(parentOf(expression));
    return cast && cast->getCastKind() == clang::CK_LValueToRValue ? cast : nullptr;
  }

  /// The object a pointer value designates: `*p`, `p[i]` or `p->member`.
  const clang::Expr* pointeeOf(const clang::Expr* value) const {
    const clang::Expr* expression = climbParentheses(value);
    const clang::Stmt* up = parentOf(expression);
    if (auto* unary = llvm::dyn_cast_or_null<clang::UnaryOperator>(up))
      return unary->getOpcode() == clang::UO_Deref ? unary : nullptr;
    if (auto* subscript = llvm::dyn_cast_or_null<clang::ArraySubscriptExpr>(up))
      return subscript->getBase()->IgnoreParens() == expression ? subscript : nullptr;
    if (auto* member = llvm::dyn_cast_or_null<clang::MemberExpr>(up))
      return member->isArrow() ? member : nullptr;
    return nullptr;
  }

  /// The callee when `value` is an argument given to a parameter of type `T*`, T not const.
  const clang::FunctionDecl* calleeTakingMutablePointer(const clang::Expr* value) const {
    const clang::Expr* argument = value;
    for (;;) {  // the pointer may be converted on the way (to void*, to a base)
      auto* cast = llvm::dyn_cast_or_null<clang::ImplicitCastExpr>(parentOf(argument));
      if (!cast) break;
      argument = cast;
    }
    auto* call = llvm::dyn_cast_or_null<clang::CallExpr>(parentOf(climbParentheses(argument)));
    const clang::FunctionDecl* callee = call ? call->getDirectCallee() : nullptr;
    if (!callee) return nullptr;
    unsigned skip = llvm::isa<clang::CXXOperatorCallExpr>(call) && llvm::isa<clang::CXXMethodDecl>(callee) ? 1 : 0;
    for (unsigned i = skip; i < call->getNumArgs() && i - skip < callee->getNumParams(); ++i)
      if (call->getArg(i) == argument || call->getArg(i)->IgnoreParens() == argument)
        return pointsToMutable(callee->getParamDecl(i - skip)->getType()) ? callee : nullptr;
    return nullptr;
  }

  const clang::Stmt* parentOf(const clang::Stmt* statement) const {
    auto parents = context_.ast.getParents(*statement);
    return parents.empty() ? nullptr : parents[0].get<clang::Stmt>();
  }

  const clang::Expr* climbParentheses(const clang::Expr* expression) const {
    while (auto* paren = llvm::dyn_cast_or_null<clang::ParenExpr>(parentOf(expression))) expression = paren;
    return expression;
  }

  /// Every function of the user's code that has a body, template patterns included.
  std::vector<const clang::FunctionDecl*> userFunctionDefinitions() const {
    class Collector : public clang::RecursiveASTVisitor<Collector> {
     public:
      explicit Collector(const ProgramContext& context) : context_(context) {}
      // The system headers hold most of the declarations and none of the user's writes.
      bool TraverseDecl(clang::Decl* decl) {
        if (decl && !llvm::isa<clang::TranslationUnitDecl>(decl) && !context_.inUserCode(decl->getLocation()))
          return true;
        return RecursiveASTVisitor::TraverseDecl(decl);
      }
      bool VisitFunctionDecl(clang::FunctionDecl* function) {
        if (function->doesThisDeclarationHaveABody() && context_.inUserCode(function->getLocation()))
          found.push_back(function);
        return true;
      }
      std::vector<const clang::FunctionDecl*> found;

     private:
      const ProgramContext& context_;
    };
    Collector collector(context_);
    collector.TraverseDecl(context_.ast.getTranslationUnitDecl());
    return collector.found;
  }

  static std::string enclosingFunctionName(const clang::VarDecl* variable) {
    auto* function = llvm::dyn_cast<clang::FunctionDecl>(variable->getParentFunctionOrMethod());
    return function ? nameWithoutInlineNamespaces(function) : std::string("a lambda");
  }

  void error(clang::SourceLocation where, const std::string& message) {
    context_.reporter.error(where, message);
    for (auto site = call_sites_.rbegin(); site != call_sites_.rend(); ++site)
      context_.reporter.note(*site, "reached from this call");
  }

  struct GlobalRead {
    clang::SourceLocation where;
    const clang::VarDecl* variable;
    std::string block;
    std::vector<clang::SourceLocation> call_sites;
  };

  ProgramContext& context_;
  std::set<const clang::VarDecl*> read_globals_;
  std::vector<GlobalRead> reads_;  // in the order the blocks were walked
  std::string block_;  // "block 'name'", "parallel_for 'name'", ...
  std::vector<clang::SourceLocation> call_sites_;  // from the block to the function being walked
  std::set<const clang::FunctionDecl*> walked_;     // each function once, for all blocks
};

}  // namespace

bool rejectHiddenState(ProgramContext& context) {
  std::vector<std::pair<const clang::Stmt*, const Directive*>> blocks(context.block_directives.begin(),
                                                                      context.block_directives.end());
  // In source order, so the errors come out in the same order on every run.
  std::sort(blocks.begin(), blocks.end(), [&](const auto& a, const auto& b) {
    return context.sources().isBeforeInTranslationUnit(a.first->getBeginLoc(), b.first->getBeginLoc());
  });
  HiddenStateChecker checker(context);
  for (const auto& [statement, directive] : blocks) checker.checkBlock(statement, *directive);
  if (!context.reporter.failed()) checker.rejectReadsOfWrittenGlobals();
  return !context.reporter.failed();
}

}  // namespace msspc
