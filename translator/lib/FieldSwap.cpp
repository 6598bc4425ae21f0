// A swap of two vector fields of the state, which the runtime does by renaming them on every
// process (Master::swap) instead of moving their elements: double buffering written the way
// people write it, `std::swap(s.cells, s.next)` or `s.cells.swap(s.next)`.
#include "Analysis.h"

#include "clang/AST/Expr.h"
#include "clang/AST/ExprCXX.h"

namespace msspc {
namespace {

/// `s.f` on the program function's state parameter: the field's index, else -1.
int stateField(const ProgramContext& context, const clang::Expr* expression) {
  auto* member = llvm::dyn_cast<clang::MemberExpr>(expression->IgnoreParenImpCasts());
  if (!member) return -1;
  auto* base = llvm::dyn_cast<clang::DeclRefExpr>(member->getBase()->IgnoreParenImpCasts());
  if (!base || base->getDecl() != context.state_parameter) return -1;
  return context.fieldIndex(llvm::dyn_cast<clang::FieldDecl>(member->getMemberDecl()));
}

}  // namespace

std::optional<FieldSwap> matchFieldSwap(const ProgramContext& context, const clang::Stmt* statement) {
  auto* expression = llvm::dyn_cast_or_null<clang::Expr>(statement);
  // Written out in the file: the master blanks the statement out of a block's body.
  if (!expression || statement->getBeginLoc().isMacroID() || statement->getEndLoc().isMacroID())
    return std::nullopt;
  expression = expression->IgnoreParenImpCasts();
  const clang::Expr* first = nullptr;
  const clang::Expr* second = nullptr;
  if (auto* call = llvm::dyn_cast<clang::CXXMemberCallExpr>(expression)) {
    const clang::CXXMethodDecl* method = call->getMethodDecl();
    if (!method || !method->getIdentifier() || method->getName() != "swap" || call->getNumArgs() != 1)
      return std::nullopt;
    first = call->getImplicitObjectArgument();
    second = call->getArg(0);
  } else if (auto* call = llvm::dyn_cast<clang::CallExpr>(expression)) {
    const clang::FunctionDecl* callee = call->getDirectCallee();
    // The standard library's swap only: a swap of the user's own may do anything else too.
    if (!callee || !callee->getIdentifier() || callee->getName() != "swap" || !callee->isInStdNamespace() ||
        call->getNumArgs() != 2)
      return std::nullopt;
    first = call->getArg(0);
    second = call->getArg(1);
  } else {
    return std::nullopt;
  }
  const int a = stateField(context, first), b = stateField(context, second);
  if (a < 0 || b < 0 || a == b) return std::nullopt;
  const StateField& fa = context.model.state.fields[a];
  const StateField& fb = context.model.state.fields[b];
  if (fa.shape == FieldShape::Whole || fb.shape == FieldShape::Whole || fa.scratch != fb.scratch) return std::nullopt;
  const clang::QualType ta = context.fields[a]->getType().getCanonicalType().getUnqualifiedType();
  const clang::QualType tb = context.fields[b]->getType().getCanonicalType().getUnqualifiedType();
  if (ta != tb) return std::nullopt;
  FieldSwap swap;
  swap.first = a;
  swap.second = b;
  swap.place = context.places.place(statement->getBeginLoc());
  return swap;
}

}  // namespace msspc
