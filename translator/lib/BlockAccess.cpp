// The read and write sets of a block, inferred from the AST: which state fields it reads
// and writes, by element or row when a parallel_for indexes them with its induction
// variable, which reduce(+) fields it adds to, and which locals it reads. Calls are
// followed into the user's functions that take the state, and judged by their signatures
// where msspc cannot see their bodies.
#include "Analysis.h"

#include "clang/AST/ParentMapContext.h"
#include "clang/Lex/Lexer.h"
#include "clang/AST/RecursiveASTVisitor.h"

#include <algorithm>
#include <optional>

namespace msspc {

bool matchCountedLoop(const clang::ForStmt* loop, CountedLoop& out) {
  auto* init = llvm::dyn_cast_or_null<clang::DeclStmt>(loop->getInit());
  if (!init || !init->isSingleDecl()) return false;
  auto* variable = llvm::dyn_cast<clang::VarDecl>(init->getSingleDecl());
  if (!variable || !variable->getType()->isIntegerType() || !variable->getInit()) return false;
  auto names = [variable](const clang::Expr* e) {
    auto* reference = llvm::dyn_cast_or_null<clang::DeclRefExpr>(e ? e->IgnoreParenImpCasts() : nullptr);
    return reference && reference->getDecl() == variable;
  };
  auto* condition = llvm::dyn_cast_or_null<clang::BinaryOperator>(loop->getCond());
  if (!condition || !names(condition->getLHS()) ||
      (condition->getOpcode() != clang::BO_LT && condition->getOpcode() != clang::BO_LE))
    return false;
  const clang::Expr* increment = loop->getInc();
  bool steps_by_one = false;
  if (auto* unary = llvm::dyn_cast_or_null<clang::UnaryOperator>(increment))
    steps_by_one = unary->isIncrementOp() && names(unary->getSubExpr());
  if (auto* compound = llvm::dyn_cast_or_null<clang::CompoundAssignOperator>(increment)) {
    auto step = compound->getRHS()->getIntegerConstantExpr(variable->getASTContext());
    steps_by_one = compound->getOpcode() == clang::BO_AddAssign && names(compound->getLHS()) && step && *step == 1;
  }
  if (!steps_by_one) return false;
  out.variable = variable;
  out.first = variable->getInit();
  out.bound = condition->getRHS();
  out.inclusive = condition->getOpcode() == clang::BO_LE;
  return true;
}

namespace {

/// How an lvalue expression is used by what contains it. Assign is a plain `=` (or
/// operator=) of the whole lvalue: it leaves nothing of the old value. Bind: a non-const
/// reference bound to it or its address taken for a pointer to non-const, a write msspc does
/// not follow through the alias.
enum class Use { Read, Write, Assign, Add, PassedMutable, Bind };

class UseClassifier {
 public:
  explicit UseClassifier(clang::ASTContext& ast) : ast_(ast) {}

  /// Inside braces a node has two parents: its place in the initializer list as written, and
  /// in the list's meaning, which is a constructor call for a class with constructors (`{s.f,
  /// 3}` inside an aggregate's braces) or the list with elided braces restored. The meaning
  /// says how the node is used.
  clang::DynTypedNode parent(const clang::DynTypedNode& node) const {
    auto parents = ast_.getParents(node);
    if (parents.empty()) return clang::DynTypedNode();
    for (const clang::DynTypedNode& up : parents)
      if (!up.get<clang::InitListExpr>()) return up;
    for (const clang::DynTypedNode& up : parents)
      if (up.get<clang::InitListExpr>()->isSemanticForm()) return up;
    return parents[0];
  }
  const clang::Stmt* parentStatement(const clang::Stmt* statement) const {
    return parent(clang::DynTypedNode::create(*statement)).get<clang::Stmt>();
  }

  /// Climbs over parentheses and casts that keep an lvalue an lvalue.
  const clang::Expr* climbTransparent(const clang::Expr* expression) const {
    for (;;) {
      const clang::Stmt* up = parentStatement(expression);
      if (auto* paren = llvm::dyn_cast_or_null<clang::ParenExpr>(up)) { expression = paren; continue; }
      auto* cast = llvm::dyn_cast_or_null<clang::ImplicitCastExpr>(up);
      if (cast && (cast->getCastKind() == clang::CK_NoOp ||
                   cast->getCastKind() == clang::CK_UncheckedDerivedToBase ||
                   cast->getCastKind() == clang::CK_DerivedToBase)) {
        expression = cast;
        continue;
      }
      return expression;
    }
  }

  Use classify(const clang::Expr* expression, const ProgramContext& context) const {
    expression = climbTransparent(expression);
    clang::DynTypedNode up = parent(clang::DynTypedNode::create(*expression));
    if (auto* variable = up.get<clang::VarDecl>()) {
      if (variable->isImplicit() && variable->getType()->isReferenceType()) return rangeForUse(variable);
      return bindsMutableReference(variable->getType()) ? Use::Bind : Use::Read;
    }
    const clang::Stmt* statement = up.get<clang::Stmt>();
    if (!statement) return Use::Read;
    if (auto* binary = llvm::dyn_cast<clang::BinaryOperator>(statement)) {
      if (!binary->isAssignmentOp() || binary->getLHS()->IgnoreParens() != expression->IgnoreParens())
        return Use::Read;
      if (binary->getOpcode() == clang::BO_Assign) return Use::Assign;
      return binary->getOpcode() == clang::BO_AddAssign ? Use::Add : Use::Write;
    }
    if (auto* unary = llvm::dyn_cast<clang::UnaryOperator>(statement)) {
      if (unary->isIncrementDecrementOp()) return Use::Write;
      if (unary->getOpcode() == clang::UO_AddrOf) return becomesPointerToConst(unary) ? Use::Read : Use::Bind;
      return Use::Read;
    }
    if (auto* member = llvm::dyn_cast<clang::MemberExpr>(statement)) {
      auto* method = llvm::dyn_cast<clang::CXXMethodDecl>(member->getMemberDecl());
      if (!method || method->isConst() || method->isStatic()) return Use::Read;
      // data(), front(), operator* on a non-const object have const twins: what the result is
      // used for decides (`const double* p = s.f.data();` reads).
      auto* call = llvm::dyn_cast_or_null<clang::CXXMemberCallExpr>(parentStatement(member));
      if (call && hasConstTwin(method)) {
        const clang::QualType result = method->getReturnType();
        if (result->isReferenceType()) return classify(call, context) == Use::Read ? Use::Read : Use::Write;
        if (result->isPointerType()) return becomesPointerToConst(call) ? Use::Read : Use::Write;
      }
      return Use::Write;
    }
    if (auto* call = llvm::dyn_cast<clang::CXXOperatorCallExpr>(statement)) {
      const clang::FunctionDecl* callee = call->getDirectCallee();
      auto* method = llvm::dyn_cast_or_null<clang::CXXMethodDecl>(callee);
      if (method && call->getNumArgs() > 0 && call->getArg(0)->IgnoreParens() == expression->IgnoreParens()) {
        if (call->getOperator() == clang::OO_PlusEqual) return Use::Add;
        if (call->getOperator() == clang::OO_Equal) return Use::Assign;
        return method->isConst() ? Use::Read : Use::Write;
      }
      return argumentUse(call, expression, method ? 1 : 0, context);
    }
    if (auto* call = llvm::dyn_cast<clang::CallExpr>(statement)) return argumentUse(call, expression, 0, context);
    if (auto* list = llvm::dyn_cast<clang::InitListExpr>(statement)) return memberInitUse(list, expression);
    if (auto* construct = llvm::dyn_cast<clang::CXXConstructExpr>(statement)) {
      const clang::CXXConstructorDecl* constructor = construct->getConstructor();
      for (unsigned i = 0; i < construct->getNumArgs() && i < constructor->getNumParams(); ++i)
        if (construct->getArg(i)->IgnoreParens() == expression->IgnoreParens())
          return bindsMutableReference(constructor->getParamDecl(i)->getType()) ? Use::PassedMutable
                                                                                : Use::Read;
      return Use::Read;
    }
    return Use::Read;
  }

 private:
  static bool bindsMutableReference(clang::QualType type) {
    return type->isReferenceType() && !type->getPointeeType().isConstQualified();
  }

  /// `Outputs out{s.f, s.g};`: an aggregate whose member is a non-const reference may write
  /// through it, as a constructor taking one may (a context struct handed to a helper).
  static Use memberInitUse(const clang::InitListExpr* list, const clang::Expr* expression) {
    const auto* record = list->getType()->getAsRecordDecl();
    if (!record) return Use::Read;  // an array's elements are values, not references
    unsigned index = 0;
    if (auto* cxx = llvm::dyn_cast<clang::CXXRecordDecl>(record)) index = cxx->getNumBases();
    for (const clang::FieldDecl* member : record->fields()) {
      if (member->isUnnamedBitfield()) continue;
      if (index >= list->getNumInits()) break;
      if (list->getInit(index)->IgnoreParens() == expression->IgnoreParens())
        return bindsMutableReference(member->getType()) ? Use::PassedMutable : Use::Read;
      ++index;
    }
    return Use::Read;
  }

  /// A pointer that is only ever a pointer to const: converted to one where it is used
  /// (`const double* p = &s.f[0];`, or passed to a `const double*` parameter).
  bool becomesPointerToConst(const clang::Expr* pointer) const {
    for (const clang::Expr* at = pointer;;) {
      const clang::Stmt* up = parentStatement(at);
      if (auto* paren = llvm::dyn_cast_or_null<clang::ParenExpr>(up)) {
        at = paren;
        continue;
      }
      auto* cast = llvm::dyn_cast_or_null<clang::ImplicitCastExpr>(up);
      if (!cast) return false;
      const clang::QualType type = cast->getType();
      if (type->isPointerType() && type->getPointeeType().isConstQualified()) return true;
      at = cast;
    }
  }

  /// A const method of the same class with the same name and number of parameters.
  static bool hasConstTwin(const clang::CXXMethodDecl* method) {
    for (const clang::NamedDecl* found : method->getParent()->lookup(method->getDeclName())) {
      auto* twin = llvm::dyn_cast<clang::CXXMethodDecl>(found);
      if (twin && twin->isConst() && twin->getNumParams() == method->getNumParams()) return true;
    }
    return false;
  }

  /// `for (auto& x : s.f)`: the implicit __range variable binds s.f; the loop variable says
  /// whether the elements are written.
  Use rangeForUse(const clang::VarDecl* range) const {
    const clang::Stmt* declaration = parent(clang::DynTypedNode::create(*range)).get<clang::Stmt>();
    auto* loop = declaration ? llvm::dyn_cast_or_null<clang::CXXForRangeStmt>(parentStatement(declaration)) : nullptr;
    if (!loop) return Use::Write;
    return bindsMutableReference(loop->getLoopVariable()->getType()) ? Use::Write : Use::Read;
  }

  Use argumentUse(const clang::CallExpr* call, const clang::Expr* expression, unsigned skip,
                  const ProgramContext&) const {
    const clang::FunctionDecl* callee = call->getDirectCallee();
    for (unsigned i = skip; i < call->getNumArgs(); ++i) {
      if (call->getArg(i)->IgnoreParens() != expression->IgnoreParens()) continue;
      if (!callee) return Use::PassedMutable;  // a call through a pointer: assume the worst
      unsigned parameter = i - skip;
      if (parameter >= callee->getNumParams()) return Use::Read;  // variadic: by value
      // Judged by the signature: what a function takes by mutable reference, it may write.
      return bindsMutableReference(callee->getParamDecl(parameter)->getType()) ? Use::PassedMutable
                                                                               : Use::Read;
    }
    return Use::Read;
  }

  clang::ASTContext& ast_;
};

class BlockAnalyzer {
 public:
  /// `loop`: a parallel_for's counted loop, null for other blocks.
  BlockAnalyzer(ProgramContext& context, BlockModel& block, const Directive& directive, const CountedLoop* loop)
      : context_(context), block_(block), directive_(directive), loop_(loop),
        induction_(loop ? loop->variable : nullptr), uses_(context.ast) {
    for (const ReduceName& name : directive.reduce) reduced_[context.fieldIndex(name.name)] = name.op;
  }

  void analyzeRegion(const clang::Stmt* region) {
    region_ = region;
    checkJumps(region);
    aliases_.insert(context_.state_parameter);
    if (block_.kind != BlockKind::Block) {
      walk(region, /*top_level=*/true);
      return;
    }
    // A block's statements all run (none can leave it early), so swaps among them may be done
    // by renaming after the block, in their order, when no other statement names their fields.
    std::vector<const clang::Stmt*> statements;
    if (auto* compound = llvm::dyn_cast<clang::CompoundStmt>(region))
      statements.assign(compound->body_begin(), compound->body_end());
    else
      statements.push_back(region);
    std::vector<std::pair<const clang::Stmt*, FieldSwap>> swaps;
    for (const clang::Stmt* statement : statements) {
      if (auto swap = matchFieldSwap(context_, statement))
        swaps.push_back({statement, *swap});
      else
        walk(statement, /*top_level=*/true);
    }
    // A swap that shares a field with one that cannot be renamed cannot be either.
    std::set<int> moved;  // fields the block reads or writes as it runs
    for (const auto& [field, access] : accesses_) moved.insert(field);
    std::vector<bool> renamed(swaps.size(), true);
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t k = 0; k < swaps.size(); ++k) {
        if (!renamed[k] || (!moved.count(swaps[k].second.first) && !moved.count(swaps[k].second.second))) continue;
        renamed[k] = false;
        moved.insert({swaps[k].second.first, swaps[k].second.second});
        changed = true;
      }
    }
    for (std::size_t k = 0; k < swaps.size(); ++k) {
      if (renamed[k]) {
        block_.swaps.push_back(swaps[k].second);
        swap_statements_.push_back(swaps[k].first);
      } else {
        walk(swaps[k].first, /*top_level=*/true);  // the fields move as any whole read and write does
      }
    }
  }

  /// The statements of the swaps in block_.swaps, in the same order.
  const std::vector<const clang::Stmt*>& swapStatements() const { return swap_statements_; }

  void finish() {
    for (auto& [field, access] : accesses_) {
      // Offsets known only at issue: the constant ones join them in the halo the master computes.
      if (!access.issue_offsets.empty() && constant_offsets_.count(field)) {
        access.issue_offsets.insert(access.issue_offsets.begin(), std::to_string(access.offset_max));
        if (access.offset_min != access.offset_max)
          access.issue_offsets.insert(access.issue_offsets.begin(), std::to_string(access.offset_min));
      }
      // A torus's offsets are of a flat k (rows of one element); with rows of another length
      // the wrapped reads are read whole.
      if (!access.wrap_offsets.empty() && (access.row_length != 1 || !access.row_length_at_issue.empty()))
        access.read_whole = true;
      if (access.read_whole) {
        access.issue_offsets.clear();
        access.wrap_offsets.clear();
      }
      warnIfReadsNeighboursItWrites(access);
      block_.accesses.push_back(access);
    }
    block_.offset_fields.assign(offset_fields_.begin(), offset_fields_.end());
    block_.locals.assign(locals_.begin(), locals_.end());
    block_.uses_state = uses_state_;
  }

 private:
  /// A parallel_for that writes f[i] and reads f a halo away: each instance is sent the values
  /// from before the loop, where the sequential program reads what an earlier iteration wrote,
  /// so the answer would depend on how the loop is cut. (A whole read is left alone: it may be
  /// of other members than the ones written, `s.p[i].b = s.p[j].a`.)
  void warnIfReadsNeighboursItWrites(const FieldAccess& access) {
    if (block_.kind != BlockKind::ParallelFor || access.write != WriteAccess::Partitioned || access.read_whole) return;
    const bool constant_neighbour = constant_offsets_.count(access.field) && access.issue_offsets.empty() &&
                                    (access.offset_min != 0 || access.offset_max != 0);
    const bool neighbour = constant_neighbour || !access.wrap_offsets.empty() ||
                           std::any_of(access.issue_offsets.begin(), access.issue_offsets.end(),
                                       [](const std::string& offset) { return offset != "0"; });
    if (!neighbour) return;
    const std::string& name = context_.model.state.fields[access.field].name;
    context_.reporter.warning(directive_.hash,
                              "parallel_for '" + block_.name + "' writes '" + name + "' at its own elements and reads it "
                              "at neighbouring ones; its instances run at once and read the values from before the "
                              "loop, where the sequential program reads what an earlier iteration wrote, so the answer "
                              "depends on how the loop is cut: read one field and write another (and std::swap them "
                              "after the loop)");
  }

  /// Visits the block's code (top_level), a callee that received the state, or (without
  /// accesses) a callee searched for recursion only.
  class Walker : public clang::RecursiveASTVisitor<Walker> {
   public:
    Walker(BlockAnalyzer& analyzer, bool top_level, bool accesses = true)
        : analyzer_(analyzer), top_level_(top_level), accesses_(accesses) {}
    bool shouldVisitLambdaBody() const { return true; }
    bool VisitDeclRefExpr(clang::DeclRefExpr* reference) {
      if (accesses_) analyzer_.reference(reference, top_level_);
      return true;
    }
    bool VisitCallExpr(clang::CallExpr* call) {
      analyzer_.call(call);
      return true;
    }
    bool VisitCXXConstructExpr(clang::CXXConstructExpr* construct) {
      analyzer_.enter(construct->getConstructor(), construct->getBeginLoc());
      return true;
    }

   private:
    BlockAnalyzer& analyzer_;
    bool top_level_;
    bool accesses_;
  };

  void walk(const clang::Stmt* region, bool top_level) {
    Walker walker(*this, top_level);
    walker.TraverseStmt(const_cast<clang::Stmt*>(region));
  }

  void reference(const clang::DeclRefExpr* reference, bool top_level) {
    const clang::ValueDecl* declaration = reference->getDecl();
    if (aliases_.count(declaration)) {
      if (top_level) uses_state_ = true;
      stateUse(reference);
      return;
    }
    if (auto* parameter = llvm::dyn_cast<clang::ParmVarDecl>(declaration)) {
      auto alias = field_aliases_.find(parameter);
      if (alias != field_aliases_.end()) {
        fieldUse(alias->second, reference);
        return;
      }
    }
    auto* variable = llvm::dyn_cast<clang::VarDecl>(declaration);
    if (!variable) return;
    if (variable == induction_) {
      if (uses_.classify(reference, context_) != Use::Read)
        context_.reporter.error(reference->getLocation(),
                                "parallel_for '" + block_.name + "' modifies its induction variable '" +
                                    variable->getNameAsString() + "'; the runtime cuts the iteration "
                                    "range into chunks, so the loop must step by one");
      return;
    }
    auto slot = context_.frame_slots.find(variable);
    if (slot == context_.frame_slots.end()) return;
    locals_.insert(slot->second);
    if (uses_.classify(reference, context_) != Use::Read)
      context_.reporter.error(reference->getLocation(),
                              std::string(mssp::spelling(block_.kind)) + " '" + block_.name + "' writes local '" +
                                  variable->getNameAsString() + "' of the program function; blocks may "
                                  "read locals (their values travel with the instance) but never write "
                                  "them: make it a state field, or declare it inside the block");
  }

  /// A use of the state: `s.f...` names one field, anything else the whole state.
  void stateUse(const clang::DeclRefExpr* reference) {
    const clang::Expr* base = uses_.climbTransparent(reference);
    auto* member = llvm::dyn_cast_or_null<clang::MemberExpr>(uses_.parentStatement(base));
    int field = -1;
    if (member && member->getBase()->IgnoreParenImpCasts() == reference)
      field = context_.fieldIndex(llvm::dyn_cast<clang::FieldDecl>(member->getMemberDecl()));
    if (field < 0) {
      wholeStateUse(reference, base);
      return;
    }
    fieldUse(field, member);
  }

  /// A use of field `field` through `named`, an expression that names all of it (`s.f`, or a
  /// helper's parameter bound to it): an optional subscript `[index]`, then members and
  /// subscripts of that.
  void fieldUse(int field, const clang::Expr* named) {
    const clang::Expr* path = uses_.climbTransparent(named);
    std::optional<PartitionedIndex> partition;
    std::string not_a_row;  // why an index shaped f[i * n + j] is not a row after all
    bool indexed = false;
    const clang::Expr* index = subscriptIndex(path);
    if (index) {
      indexed = true;
      if (auto offset = inductionOffset(index)) partition = PartitionedIndex{Offset{1}, *offset, true, nullptr, "1"};
      else partition = rowIndex(index, not_a_row);
      path = uses_.climbTransparent(subscriptOf(path));
    }
    bool deeper = false;  // a member, element or row inside f or f[index]
    for (;;) {
      const clang::Stmt* up = uses_.parentStatement(path);
      auto* sub_member = llvm::dyn_cast_or_null<clang::MemberExpr>(up);
      if (sub_member && llvm::isa<clang::FieldDecl>(sub_member->getMemberDecl())) {
        path = uses_.climbTransparent(sub_member);
        deeper = true;
        continue;
      }
      if (const clang::Expr* subscript = subscriptOf(path)) {
        path = uses_.climbTransparent(subscript);
        deeper = true;
        continue;
      }
      break;
    }
    if (!indexed && !deeper && followField(field, path)) return;
    Use use = uses_.classify(path, context_);
    // Only an unconditional `s.f = ...` (or `s.f[i] = ...` in a parallel_for) replaces all
    // of what the block sends back; any other assignment leaves some of the old value.
    if (use == Use::Assign &&
        (deeper || !unconditional(path, partition ? partition->column_loop : nullptr) ||
         (partition && !partition->covers_row)))
      use = Use::Write;
    if (index && !partition && use == Use::Read && !reduced_.count(field) &&
        context_.model.state.fields[field].shape != FieldShape::Whole) {
      std::set<int> read_by_offsets;
      const std::vector<std::string> offsets = torusOffsets(index, read_by_offsets);
      if (!offsets.empty()) {
        FieldAccess& access = accesses_[field];
        access.field = field;
        access.read_partitioned = true;
        for (const std::string& offset : offsets)
          if (std::find(access.wrap_offsets.begin(), access.wrap_offsets.end(), offset) == access.wrap_offsets.end())
            access.wrap_offsets.push_back(offset);
        offset_fields_.insert(read_by_offsets.begin(), read_by_offsets.end());
        return;
      }
    }
    record(field, use, indexed, partition, path->getExprLoc(), path, not_a_row);
  }


  /// `laplacian(s.p, n, i)`: a field passed by reference to a helper msspc can see is followed
  /// into it, so that the helper's `u[idx - n]` is the partitioned read it is, not a whole read.
  bool followField(int field, const clang::Expr* argument) {
    auto* call = llvm::dyn_cast_or_null<clang::CallExpr>(uses_.parentStatement(argument));
    if (!call || llvm::isa<clang::CXXOperatorCallExpr>(call)) return false;
    const clang::FunctionDecl* callee = call->getDirectCallee();
    const clang::FunctionDecl* definition = callee ? callee->getDefinition() : nullptr;
    if (!definition || !definition->hasBody() || !context_.inUserCode(definition->getLocation())) return false;
    for (unsigned i = 0; i < call->getNumArgs() && i < definition->getNumParams(); ++i) {
      if (call->getArg(i)->IgnoreParenImpCasts() != argument->IgnoreParenImpCasts()) continue;
      const clang::ParmVarDecl* parameter = definition->getParamDecl(i);
      if (!parameter->getType()->isLValueReferenceType() || following_.count(definition)) return false;
      field_aliases_[parameter] = field;
      enterCall(call, definition, [&] { walk(definition->getBody(), /*top_level=*/false); });
      field_aliases_.erase(parameter);
      return true;
    }
    return false;
  }

  /// Runs `visit` over a callee's body with its parameters bound to the call's arguments, so
  /// that an index or offset in the callee can be traced back to the block's own variables.
  /// A callee is walked once per call (its offsets depend on the arguments) and never while
  /// it is already being walked: recursion is reported by enter().
  template <class Visit>
  void enterCall(const clang::CallExpr* call, const clang::FunctionDecl* definition, Visit visit) {
    for (unsigned i = 0; i < call->getNumArgs() && i < definition->getNumParams(); ++i)
      bindings_[definition->getParamDecl(i)] = call->getArg(i);
    following_.insert(definition);
    call_sites_.push_back(call);
    visit();
    call_sites_.pop_back();
    following_.erase(definition);
    for (unsigned i = 0; i < call->getNumArgs() && i < definition->getNumParams(); ++i)
      bindings_.erase(definition->getParamDecl(i));
  }

  /// A block runs as a function on a slave: it cannot return from the program function,
  /// nor break out of a loop around it. `continue` in a loop's body ends its iteration.
  void checkJumps(const clang::Stmt* statement) {
    if (!statement || llvm::isa<clang::LambdaExpr>(statement)) return;
    bool is_break = llvm::isa<clang::BreakStmt>(statement);
    if (llvm::isa<clang::ReturnStmt>(statement) || llvm::isa<clang::GotoStmt>(statement) ||
        ((is_break || llvm::isa<clang::ContinueStmt>(statement)) && escapesRegion(statement, is_break))) {
      bool continues = llvm::isa<clang::ContinueStmt>(statement);
      if (continues && block_.kind != BlockKind::Block) {
        block_.continues = true;  // ends this iteration, as in the source
      } else {
        std::string what = llvm::isa<clang::ReturnStmt>(statement) ? "return" : llvm::isa<clang::GotoStmt>(statement) ? "goto"
                           : is_break ? "break" : "continue";
        context_.reporter.error(statement->getBeginLoc(),
                                std::string(mssp::spelling(block_.kind)) + " '" + block_.name + "' " +
                                    (what == "return" || what == "goto" ? "uses '" + what + "'" : "has a '" + what + "' that leaves it") +
                                    "; a block runs to its end on a slave, so control cannot leave it early: set a state "
                                    "field and test it in the program function's control flow");
      }
    }
    for (const clang::Stmt* child : statement->children()) checkJumps(child);
  }

  /// A break or continue whose loop (or, for break, switch) is outside the region. The region
  /// itself counts: a block that is a loop or a switch holds what its break leaves.
  bool escapesRegion(const clang::Stmt* jump, bool is_break) const {
    for (const clang::Stmt* at = uses_.parentStatement(jump); at; at = uses_.parentStatement(at)) {
      if (llvm::isa<clang::ForStmt>(at) || llvm::isa<clang::WhileStmt>(at) || llvm::isa<clang::DoStmt>(at) ||
          llvm::isa<clang::CXXForRangeStmt>(at))
        return false;
      if (is_break && llvm::isa<clang::SwitchStmt>(at)) return false;
      if (at == region_) break;
    }
    return true;
  }

  /// The assignment whose left side is `target` runs whenever the block runs: it is a
  /// statement of the block's region itself, not inside a branch, loop or lambda, except
  /// `column_loop`, the loop over a row's elements that `target` indexes (f[i * n + j]), and
  /// no `continue` (or break of the column loop) can skip it.
  bool unconditional(const clang::Expr* target, const clang::ForStmt* column_loop) const {
    if (block_.continues) return false;
    if (column_loop && containsJump(column_loop->getBody())) column_loop = nullptr;
    const clang::Stmt* assignment = uses_.parentStatement(target);
    for (const clang::Stmt* at = assignment; at;) {
      if (at == region_) return true;
      const clang::Stmt* up = uses_.parentStatement(at);
      if (up == region_) return true;
      const bool through = llvm::isa_and_nonnull<clang::CompoundStmt>(up) ||
                           llvm::isa_and_nonnull<clang::ExprWithCleanups>(up) ||
                           (up && up == column_loop && at == column_loop->getBody());
      if (!through) return false;
      at = up;
    }
    return false;
  }

  static bool containsJump(const clang::Stmt* statement) {
    if (!statement) return false;
    if (llvm::isa<clang::BreakStmt>(statement) || llvm::isa<clang::ContinueStmt>(statement)) return true;
    for (const clang::Stmt* child : statement->children())
      if (containsJump(child)) return true;
    return false;
  }

  /// The index when `expression` is the base of a subscript (built-in or operator[]).
  /// The subscript `expression[index]` (a vector's operator[], or a built-in array's, reached
  /// through its decay to a pointer), or nullptr.
  const clang::Expr* subscriptOf(const clang::Expr* expression) const {
    const clang::Stmt* up = uses_.parentStatement(expression);
    auto* decay = llvm::dyn_cast_or_null<clang::ImplicitCastExpr>(up);
    if (decay && decay->getCastKind() == clang::CK_ArrayToPointerDecay) up = uses_.parentStatement(decay);
    if (auto* subscript = llvm::dyn_cast_or_null<clang::ArraySubscriptExpr>(up))
      if (subscript->getBase()->IgnoreParenImpCasts() == expression->IgnoreParenImpCasts()) return subscript;
    if (auto* call = llvm::dyn_cast_or_null<clang::CXXOperatorCallExpr>(up))
      if (call->getOperator() == clang::OO_Subscript && call->getNumArgs() == 2 &&
          call->getArg(0)->IgnoreParenImpCasts() == expression->IgnoreParenImpCasts())
        return call;
    return nullptr;
  }
  const clang::Expr* subscriptIndex(const clang::Expr* expression) const {
    const clang::Expr* subscript = subscriptOf(expression);
    if (!subscript) return nullptr;
    if (auto* array = llvm::dyn_cast<clang::ArraySubscriptExpr>(subscript)) return array->getIdx();
    return llvm::cast<clang::CXXOperatorCallExpr>(subscript)->getArg(1);
  }

  /// An offset c of an index `f[i + c]`: a constant plus, when c is loop-invariant but not
  /// constant, terms in the spelling of the master's step function (`+ (mssp_frame.n)`).
  struct Offset {
    int64_t constant = 0;
    std::string invariant;  // empty when c is the constant alone
    std::set<int> fields;   // state fields the invariant terms read

    Offset() = default;
    explicit Offset(int64_t constant, std::string invariant = {}, std::set<int> fields = {})
        : constant(constant), invariant(std::move(invariant)), fields(std::move(fields)) {}
    std::string text() const {
      if (invariant.empty()) return std::to_string(constant);
      return constant == 0 ? standalone(invariant) : std::to_string(constant) + " " + invariant;
    }
    Offset plus(const Offset& other, bool subtract) const {
      Offset sum = *this;
      sum.constant = subtract ? constant - other.constant : constant + other.constant;
      if (!other.invariant.empty()) {
        const std::string terms = subtract ? "- (" + standalone(other.invariant) + ")" : other.invariant;
        sum.invariant = sum.invariant.empty() ? terms : sum.invariant + " " + terms;
      }
      sum.fields.insert(other.fields.begin(), other.fields.end());
      return sum;
    }
    Offset times(const Offset& other) const {
      const bool zero = (invariant.empty() && constant == 0) || (other.invariant.empty() && other.constant == 0);
      if (zero) return Offset{};
      if (invariant.empty() && other.invariant.empty()) return Offset{constant * other.constant};
      Offset product{0, "+ ((" + text() + ") * (" + other.text() + "))", fields};
      product.fields.insert(other.fields.begin(), other.fields.end());
      return product;
    }
    bool sameInvariant(const Offset& other) const { return invariant == other.invariant; }
    // Terms as an expression of their own: "+ (a) - (b)" is "(a) - (b)".
    static std::string standalone(const std::string& terms) {
      return terms.rfind("+ ", 0) == 0 ? terms.substr(2) : terms;
    }
  };

  /// A partitioned index: iteration i touches f[i * row_length + offset + j] for the j of a
  /// column loop that keeps 0 <= j < row_length (a flat 2-D array), or f[i + offset] (row_length
  /// 1, no column loop).
  struct PartitionedIndex {
    Offset row_length{1};
    Offset offset;
    bool covers_row = true;  // j takes every value of [0, row_length)
    const clang::ForStmt* column_loop = nullptr;
    std::string spelled_length = "1";  // the row length as the source writes it, for messages
  };

  /// The terms of a flat index i * n + c + j as rowIndex gathers them.
  struct FlatTerms {
    std::optional<Offset> row_length;  // n, from the term (i + a) * n
    const clang::Expr* length = nullptr;  // n as written
    Offset offset;                     // c, a * n included
    const clang::VarDecl* column = nullptr;
    const clang::ForStmt* column_loop = nullptr;
  };

  /// `f[i * n + j]`, `f[(i - 1) * n + j]`, `f[k + n]` with `const int k = i * n + j;`: rows of a
  /// flat array, when n is loop-invariant and j is the variable of a counted loop (that does
  /// not change it) with 0 <= j < n (its bound n, or n minus a constant). `not_a_row` says why
  /// an index of that shape does not qualify.
  std::optional<PartitionedIndex> rowIndex(const clang::Expr* index, std::string& not_a_row) const {
    FlatTerms terms;
    if (!collectFlat(index, false, terms) || !terms.row_length || !terms.column) return std::nullopt;
    const std::string column = terms.column->getNameAsString();
    const std::string length = text(terms.length);
    CountedLoop loop;
    matchCountedLoop(terms.column_loop, loop);
    auto first = invariantOffset(loop.first);
    auto bound = invariantOffset(loop.bound);
    if (bound && loop.inclusive) bound = bound->plus(Offset{1}, false);
    if (!first || !first->invariant.empty() || first->constant < 0) {
      not_a_row = "the loop over '" + column + "' must start at a constant 0 or more, so that the row of i is "
                  "its elements [i * " + length + ", i * " + length + " + " + length + ")";
      return std::nullopt;
    }
    if (!bound || !bound->sameInvariant(*terms.row_length) || bound->constant > terms.row_length->constant) {
      not_a_row = "the loop over '" + column + "' must end at the row length '" + length + "' (or before it: '" +
                  column + " < " + length + " - 1'), written the same way, so that the row of i is its elements "
                  "[i * " + length + ", i * " + length + " + " + length + ")";
      return std::nullopt;
    }
    const bool covers_row = first->constant == 0 && bound->constant == terms.row_length->constant;
    return PartitionedIndex{*terms.row_length, terms.offset, covers_row, terms.column_loop, length};
  }

  bool collectFlat(const clang::Expr* expression, bool negative, FlatTerms& terms) const {
    expression = expression->IgnoreParenImpCasts();
    if (auto invariant = invariantOffset(expression)) {
      terms.offset = terms.offset.plus(*invariant, negative);
      return true;
    }
    if (auto* binary = llvm::dyn_cast<clang::BinaryOperator>(expression)) {
      const clang::Expr* left = binary->getLHS();
      const clang::Expr* right = binary->getRHS();
      switch (binary->getOpcode()) {
        case clang::BO_Add: return collectFlat(left, negative, terms) && collectFlat(right, negative, terms);
        case clang::BO_Sub: return collectFlat(left, negative, terms) && collectFlat(right, !negative, terms);
        case clang::BO_Mul:
          if (negative || terms.row_length) return false;
          for (auto [row, length] : {std::pair{left, right}, std::pair{right, left}}) {
            auto start = inductionOffset(row);  // i + a
            auto invariant = start ? invariantOffset(length) : std::nullopt;
            if (!invariant) continue;
            terms.row_length = *invariant;
            terms.length = length;
            terms.offset = terms.offset.plus(start->times(*invariant), false);
            return true;
          }
          return false;
        default: return false;
      }
    }
    auto* reference = llvm::dyn_cast<clang::DeclRefExpr>(expression);
    auto* variable = reference ? llvm::dyn_cast<clang::VarDecl>(reference->getDecl()) : nullptr;
    if (!variable) return false;
    if (const clang::ForStmt* loop = columnLoop(variable)) {
      if (negative || terms.column) return false;
      terms.column = variable;
      terms.column_loop = loop;
      return true;
    }
    if (const clang::Expr* value = fixedValue(variable)) return collectFlat(value, negative, terms);
    return false;
  }

  /// The counted loop that declares `variable` and never changes it in its body.
  const clang::ForStmt* columnLoop(const clang::VarDecl* variable) const {
    if (variable == induction_) return nullptr;
    auto* declaration = uses_.parent(clang::DynTypedNode::create(*variable)).get<clang::DeclStmt>();
    auto* loop = declaration ? llvm::dyn_cast_or_null<clang::ForStmt>(uses_.parentStatement(declaration)) : nullptr;
    CountedLoop counted;
    if (!loop || loop->getInit() != declaration || !matchCountedLoop(loop, counted) || counted.variable != variable ||
        assignedIn(variable, loop->getBody()))
      return nullptr;
    return loop;
  }

  /// The expression a fixed local stands for (fixedValue), through parentheses and casts.
  const clang::Expr* valueOf(const clang::Expr* expression) const {
    for (;;) {
      expression = expression->IgnoreParenImpCasts();
      auto* reference = llvm::dyn_cast<clang::DeclRefExpr>(expression);
      auto* variable = reference ? llvm::dyn_cast<clang::VarDecl>(reference->getDecl()) : nullptr;
      const clang::Expr* value = variable && variable != induction_ ? fixedValue(variable) : nullptr;
      if (!value) return expression;
      expression = value;
    }
  }

  /// `k / n` (`op` BO_Div: the row of k) or `k % n` (BO_Rem: its column), k the induction
  /// variable and n loop-invariant: n.
  std::optional<Offset> gridCoordinate(const clang::Expr* expression, clang::BinaryOperatorKind op) const {
    auto* binary = llvm::dyn_cast<clang::BinaryOperator>(valueOf(expression));
    if (!binary || binary->getOpcode() != op || !isInduction(binary->getLHS())) return std::nullopt;
    return invariantOffset(binary->getRHS());
  }

  /// A sum of one grid coordinate (gridCoordinate, added) and loop-invariant terms: the
  /// coordinate's n in `n`, the terms in `shift`.
  bool coordinatePlus(const clang::Expr* expression, clang::BinaryOperatorKind op, bool negative,
                      std::optional<Offset>& n, Offset& shift) const {
    expression = valueOf(expression);
    if (auto invariant = invariantOffset(expression)) {
      shift = shift.plus(*invariant, negative);
      return true;
    }
    auto* binary = llvm::dyn_cast<clang::BinaryOperator>(expression);
    if (binary && (binary->getOpcode() == clang::BO_Add || binary->getOpcode() == clang::BO_Sub))
      return coordinatePlus(binary->getLHS(), op, negative, n, shift) &&
             coordinatePlus(binary->getRHS(), op, binary->getOpcode() == clang::BO_Sub ? !negative : negative, n, shift);
    if (negative || n) return false;
    n = gridCoordinate(expression, op);
    return n.has_value();
  }

  /// One coordinate of a torus index: plain (`i`, `j`) or wrapped (`(i + c) % n`), as the
  /// offsets it adds to k in units of `unit` (n for a row, 1 for a column), in the master's
  /// spelling; the coordinates' n in `n`.
  std::optional<std::vector<std::string>> torusCoordinate(const clang::Expr* expression, clang::BinaryOperatorKind op,
                                                          std::optional<Offset>& n) const {
    const auto same = [&n](const Offset& mine) {
      if (!n) n = mine;
      return n->constant == mine.constant && n->sameInvariant(mine);
    };
    if (auto plain = gridCoordinate(expression, op)) {
      if (!same(*plain)) return std::nullopt;
      return std::vector<std::string>{"0"};
    }
    auto* remainder = llvm::dyn_cast<clang::BinaryOperator>(valueOf(expression));
    if (!remainder || remainder->getOpcode() != clang::BO_Rem) return std::nullopt;
    std::optional<Offset> coordinate_n;
    Offset shift;
    auto modulus = invariantOffset(remainder->getRHS());
    if (!modulus || !coordinatePlus(remainder->getLHS(), op, false, coordinate_n, shift) ||
        !same(*coordinate_n) || !same(*modulus))
      return std::nullopt;
    // (x + c) % n - x is c mod n, or that minus n once x + c passes n (x in [0, n)). The master
    // computes it at every issue, even of a loop without iterations: n may be 0 then.
    const std::string size = "(" + n->text() + ")";
    const std::string step =
        "(" + size + " == 0 ? 0 : ((" + shift.text() + ") % " + size + " + " + size + ") % " + size + ")";
    return std::vector<std::string>{step, "(" + step + " - " + size + ")"};
  }

  /// The loop runs k over [a, n * n) with a a constant 0 or more, so that i = k / n and
  /// j = k % n stay in [0, n), where the torus's two offsets per coordinate are all there are
  /// (a loop past n * n would wrap rows it reads by other offsets). The bound may be a const
  /// local of the program function (`const int cells = n * n;`).
  bool loopCoversGrid(const Offset& n) const {
    auto first = invariantOffset(loop_->first);
    if (!first || !first->invariant.empty() || first->constant < 0 || loop_->inclusive) return false;
    const clang::Expr* bound = valueOf(loop_->bound);
    for (int hops = 0; hops < 8; ++hops) {  // through const locals of the program function
      auto* reference = llvm::dyn_cast<clang::DeclRefExpr>(bound);
      auto* variable = reference ? llvm::dyn_cast<clang::VarDecl>(reference->getDecl()) : nullptr;
      if (!variable || !variable->getType().isConstQualified() || !variable->getInit()) break;
      bound = valueOf(variable->getInit());
    }
    auto* product = llvm::dyn_cast<clang::BinaryOperator>(bound);
    if (!product || product->getOpcode() != clang::BO_Mul) return false;
    auto left = invariantOffset(product->getLHS()), right = invariantOffset(product->getRHS());
    const auto is_n = [&n](const std::optional<Offset>& o) {
      return o && o->constant == n.constant && o->sameInvariant(n);
    };
    return is_n(left) && is_n(right);
  }

  /// Neighbours on a torus over a flat k of rows of n (i = k / n, j = k % n, written out or as
  /// locals): `((i + c) % n) * n + j`, `i * n + (j + c) % n`, both wrapped, either order of
  /// the sum and the product. The index is k plus one of the offsets returned, which the master
  /// computes at issue (exact for any n and c); empty when the index is no such neighbour.
  std::vector<std::string> torusOffsets(const clang::Expr* index, std::set<int>& fields) const {
    auto* sum = llvm::dyn_cast<clang::BinaryOperator>(valueOf(index));
    if (!sum || sum->getOpcode() != clang::BO_Add || !loop_) return {};
    for (auto [row_term, column_term] : {std::pair{sum->getLHS(), sum->getRHS()}, std::pair{sum->getRHS(), sum->getLHS()}}) {
      auto* product = llvm::dyn_cast<clang::BinaryOperator>(valueOf(row_term));
      if (!product || product->getOpcode() != clang::BO_Mul) continue;
      for (auto [row, length] : {std::pair{product->getLHS(), product->getRHS()}, std::pair{product->getRHS(), product->getLHS()}}) {
        std::optional<Offset> n;
        auto rows = torusCoordinate(row, clang::BO_Div, n);
        auto columns = rows ? torusCoordinate(column_term, clang::BO_Rem, n) : std::nullopt;
        auto row_length = columns ? invariantOffset(length) : std::nullopt;
        if (!row_length || row_length->constant != n->constant || !row_length->sameInvariant(*n)) continue;
        if (!loopCoversGrid(*n)) return {};
        if (rows->size() == 1 && columns->size() == 1) return {};  // k itself: not a neighbour across an edge
        std::vector<std::string> offsets;
        for (const std::string& r : *rows)
          for (const std::string& c : *columns)
            offsets.push_back(r == "0" ? c : c == "0" ? r + " * (" + n->text() + ")" : r + " * (" + n->text() + ") + " + c);
        fields.insert(n->fields.begin(), n->fields.end());
        return offsets;
      }
    }
    return {};
  }

  /// The induction variable plus an offset: `i`, `i + c`, `c + i`, `i - c`, and sums of those
  /// (`i - 1 + n`), where c is a constant or a loop-invariant value (invariantOffset).
  std::optional<Offset> inductionOffset(const clang::Expr* index) const {
    if (!induction_) return std::nullopt;
    index = index->IgnoreParenImpCasts();
    if (isInduction(index)) return Offset{};
    auto* binary = llvm::dyn_cast<clang::BinaryOperator>(index);
    if (!binary || (binary->getOpcode() != clang::BO_Add && binary->getOpcode() != clang::BO_Sub))
      return std::nullopt;
    const bool subtract = binary->getOpcode() == clang::BO_Sub;
    if (auto left = inductionOffset(binary->getLHS()))
      if (auto right = invariantOffset(binary->getRHS())) return left->plus(*right, subtract);
    if (!subtract)
      if (auto right = inductionOffset(binary->getRHS()))
        if (auto left = invariantOffset(binary->getLHS())) return right->plus(*left, false);
    return std::nullopt;
  }

  /// The induction variable itself: `i`, a const local copy of it, or a helper's parameter
  /// the call bound to it and the helper never changes.
  bool isInduction(const clang::Expr* expression) const {
    auto* reference = llvm::dyn_cast<clang::DeclRefExpr>(expression->IgnoreParenImpCasts());
    auto* variable = reference ? llvm::dyn_cast<clang::VarDecl>(reference->getDecl()) : nullptr;
    if (!variable) return false;
    if (variable == induction_) return true;
    if (const clang::Expr* value = fixedValue(variable)) return isInduction(value);
    return false;
  }

  /// What a variable of the block or of a helper it calls stands for throughout: the argument
  /// a parameter is bound to (when the helper never assigns it), or the initializer of a local
  /// that is const or never assigned after it (`int k = i * n + j;`).
  const clang::Expr* fixedValue(const clang::VarDecl* variable) const {
    if (auto* parameter = llvm::dyn_cast<clang::ParmVarDecl>(variable)) {
      auto bound = bindings_.find(parameter);
      if (bound == bindings_.end()) return nullptr;
      if (parameter->getType()->isReferenceType() && !parameter->getType()->getPointeeType().isConstQualified())
        return nullptr;
      auto* function = llvm::dyn_cast<clang::FunctionDecl>(parameter->getDeclContext());
      return function && !assignedIn(parameter, function->getBody()) ? bound->second : nullptr;
    }
    if (!variable->hasLocalStorage() || !variable->getInit() || context_.frame_slots.count(variable) ||
        variable->getType()->isReferenceType())
      return nullptr;
    if (variable->getType().isConstQualified()) return variable->getInit();
    auto* function = llvm::dyn_cast<clang::FunctionDecl>(variable->getDeclContext());
    return function && function->getBody() && !assignedIn(variable, function->getBody()) ? variable->getInit() : nullptr;
  }

  bool assignedIn(const clang::VarDecl* variable, const clang::Stmt* body) const {
    struct Finder : clang::RecursiveASTVisitor<Finder> {
      Finder(const clang::VarDecl* variable, const BlockAnalyzer& analyzer) : variable(variable), analyzer(analyzer) {}
      bool VisitDeclRefExpr(clang::DeclRefExpr* reference) {
        if (reference->getDecl() == variable && analyzer.uses_.classify(reference, analyzer.context_) != Use::Read)
          assigned = true;
        return !assigned;
      }
      const clang::VarDecl* variable;
      const BlockAnalyzer& analyzer;
      bool assigned = false;
    } finder(variable, *this);
    finder.TraverseStmt(const_cast<clang::Stmt*>(body));
    return finder.assigned;
  }

  /// A value no iteration of the loop changes, which the master can compute when it issues
  /// the loop: integer constants, the program function's locals, arithmetic scalar fields
  /// (the loop cannot write them: it may only add to its reduce() fields, which it cannot
  /// read), and +, -, * of those, through const locals and helpers' parameters.
  std::optional<Offset> invariantOffset(const clang::Expr* expression) const {
    expression = expression->IgnoreParenImpCasts();
    if (!expression->getType()->isIntegerType()) return std::nullopt;
    if (auto constant = expression->getIntegerConstantExpr(context_.ast)) return Offset{constant->getExtValue()};
    if (auto* reference = llvm::dyn_cast<clang::DeclRefExpr>(expression)) {
      auto* variable = llvm::dyn_cast<clang::VarDecl>(reference->getDecl());
      if (!variable || variable == induction_) return std::nullopt;
      auto slot = context_.frame_slots.find(variable);
      if (slot != context_.frame_slots.end())
        return Offset{0, "+ (mssp_frame." + context_.model.frame[slot->second].frame_name + ")"};
      if (const clang::Expr* value = fixedValue(variable)) return invariantOffset(value);
      return std::nullopt;
    }
    if (auto* member = llvm::dyn_cast<clang::MemberExpr>(expression)) {
      auto* base = llvm::dyn_cast<clang::DeclRefExpr>(member->getBase()->IgnoreParenImpCasts());
      const int field = base && aliases_.count(base->getDecl())
                            ? context_.fieldIndex(llvm::dyn_cast<clang::FieldDecl>(member->getMemberDecl()))
                            : -1;
      if (field < 0 || !context_.model.state.fields[field].arithmetic_scalar || reduced_.count(field))
        return std::nullopt;
      Offset offset{0, "+ (" + context_.state_parameter->getNameAsString() + "." + context_.model.state.fields[field].name + ")"};
      offset.fields.insert(field);
      return offset;
    }
    if (auto* unary = llvm::dyn_cast<clang::UnaryOperator>(expression)) {
      if (unary->getOpcode() != clang::UO_Minus) return std::nullopt;
      if (auto operand = invariantOffset(unary->getSubExpr())) return Offset{}.plus(*operand, true);
      return std::nullopt;
    }
    auto* binary = llvm::dyn_cast<clang::BinaryOperator>(expression);
    if (!binary) return std::nullopt;
    const auto opcode = binary->getOpcode();
    if (opcode != clang::BO_Add && opcode != clang::BO_Sub && opcode != clang::BO_Mul) return std::nullopt;
    auto left = invariantOffset(binary->getLHS());
    auto right = left ? invariantOffset(binary->getRHS()) : std::nullopt;
    if (!right) return std::nullopt;
    if (opcode != clang::BO_Mul) return left->plus(*right, opcode == clang::BO_Sub);
    return left->times(*right);
  }

  void wholeStateUse(const clang::DeclRefExpr* reference, const clang::Expr* base) {
    const clang::Stmt* up = uses_.parentStatement(base);
    auto* call = llvm::dyn_cast_or_null<clang::CallExpr>(up);
    const clang::FunctionDecl* callee = call ? call->getDirectCallee() : nullptr;
    if (callee && !llvm::isa<clang::CXXOperatorCallExpr>(call)) {
      for (unsigned i = 0; i < call->getNumArgs() && i < callee->getNumParams(); ++i) {
        if (call->getArg(i)->IgnoreParenImpCasts() != reference) continue;
        const clang::FunctionDecl* definition = callee->getDefinition();
        const clang::ParmVarDecl* parameter = callee->getParamDecl(i);
        if (definition && context_.inUserCode(definition->getLocation()) &&
            parameter->getType()->isReferenceType()) {
          // Follow the state into the callee: its accesses are whole-field accesses.
          followState(definition, i, call);
          return;
        }
        bool mutable_reference = parameter->getType()->isReferenceType() &&
                                 !parameter->getType()->getPointeeType().isConstQualified() &&
                                 !context_.isPureFunction(callee);
        everyField(mutable_reference ? Use::PassedMutable : Use::Read, reference->getLocation());
        return;
      }
    }
    everyField(uses_.classify(base, context_), reference->getLocation());
  }

  void followState(const clang::FunctionDecl* definition, unsigned parameter_index, const clang::CallExpr* call) {
    const clang::ParmVarDecl* parameter = definition->getParamDecl(parameter_index);
    if (following_.count(definition)) return;
    const bool was_alias = !aliases_.insert(parameter).second;
    enterCall(call, definition, [&] { walk(definition->getBody(), /*top_level=*/false); });
    if (!was_alias) aliases_.erase(parameter);
  }

  void everyField(Use use, clang::SourceLocation where) {
    for (size_t field = 0; field < context_.fields.size(); ++field)
      record(static_cast<int>(field), use, false, std::nullopt, where, nullptr, {});
  }

  /// `target` is the expression used (the field, or an element or member of it), or null when
  /// the use is of the whole state.
  /// `not_a_row`: why the index, shaped as a row of a flat array, is not one (for the error).
  void record(int field, Use use, bool indexed, const std::optional<PartitionedIndex>& partition,
              clang::SourceLocation where, const clang::Expr* target, std::string not_a_row) {
    FieldAccess& access = accesses_[field];
    access.field = field;
    const StateField& model = context_.model.state.fields[field];
    bool vector_field = model.shape != FieldShape::Whole;
    bool partitioned = indexed && partition.has_value() && vector_field;
    if (partitioned) {  // one row length per field and block: the runtime's access has one
      auto [earlier, first] = row_lengths_.emplace(field, *partition);
      const Offset& length = earlier->second.row_length;
      if (!first && !(length.sameInvariant(partition->row_length) && length.constant == partition->row_length.constant)) {
        not_a_row = "the block indexes '" + model.name + "' both as rows of " + earlier->second.spelled_length +
                    " and of " + partition->spelled_length + " elements";
        partitioned = false;
      } else if (first) {
        setRowLength(access, partition->row_length);
      }
    }
    const Offset* offset = partitioned ? &partition->offset : nullptr;
    bool own_element = partitioned && offset->constant == 0 && offset->invariant.empty();  // f[i], f[i * n + j]
    if (auto reduced = reduced_.find(field); reduced != reduced_.end()) {
      const ReduceOp op = reduced->second;
      const bool allowed = op == ReduceOp::Sum ? use == Use::Add || use == Use::PassedMutable
                           : !target       ? false
                           : use == Use::Read ? readInExtremumUpdate(target, op)
                                              : extremumUpdate(target, op);
      if (allowed) {
        if (use != Use::Read) access.write = WriteAccess::Reduce;
        return;
      }
      const std::string verb = use == Use::Read   ? "reads"
                               : use == Use::Bind ? "binds a non-const reference or pointer to"
                                                  : "assigns";
      const std::string alias = use == Use::Bind ? "; msspc does not follow what is done through the alias, so "
                                                   "work on the field itself"
                                                 : "";
      if (op == ReduceOp::Sum) {
        error(where, "parallel_for '" + block_.name + "' " + verb + " reduce(+) field '" + model.name +
                         "'; inside the loop a reduced field may only be added to ('" + model.name + " += x' or '" +
                         model.name + "[k] += x'), because each chunk starts from zero and the partial sums are "
                         "added at commit" + alias);
      } else {
        const bool max = op == ReduceOp::Max;
        error(where, std::string("parallel_for '") + block_.name + "' " + verb + " reduce(" + mssp::spelling(op) +
                         ") field '" + model.name + "' other than as a running " + (max ? "maximum" : "minimum") +
                         "; inside the loop it may only be updated as '" + model.name + " = std::" +
                         mssp::spelling(op) + "(" + model.name + ", x)' or 'if (x " + (max ? ">" : "<") + " " +
                         model.name + ") " + model.name + " = x' (also element by element), because each chunk "
                         "starts from the " + (max ? "lowest" : "highest") + " value and the master keeps the " +
                         (max ? "largest" : "smallest") + " of the partials" + alias);
      }
      return;
    }
    // A write reads what it writes too, unless it replaces all of it: a slave sends back
    // what the block wrote, so it must hold the current value of what the block may leave.
    bool replaces_all = use == Use::Assign && (!indexed || own_element);
    if (!replaces_all && partitioned) {
      if (offset->invariant.empty() && access.row_length_at_issue.empty()) {
        if (!constant_offsets_.insert(field).second) {
          access.offset_min = std::min(access.offset_min, offset->constant);
          access.offset_max = std::max(access.offset_max, offset->constant);
        } else {
          access.offset_min = access.offset_max = offset->constant;
        }
      } else if (std::find(access.issue_offsets.begin(), access.issue_offsets.end(), offset->text()) ==
                 access.issue_offsets.end()) {
        access.issue_offsets.push_back(offset->text());
        offset_fields_.insert(offset->fields.begin(), offset->fields.end());
      }
      access.read_partitioned = true;
    } else if (!replaces_all) {
      access.read_whole = true;
    }
    if (use == Use::Read) return;
    if (block_.kind != BlockKind::ParallelFor) {
      if (model.scratch && scratch_reported_.insert(field).second)
        error(where, std::string(mssp::spelling(block_.kind)) + " '" + block_.name + "' writes scratch field '" +
                         model.name + "' as a whole; the rows of a scratch field stay on the slaves that "
                         "wrote them, and a whole write would have to come back to the master: write " +
                         model.name + "[i] in a parallel_for over its rows, or remove '" + model.name +
                         "' from the program's scratch()");
      access.write = WriteAccess::Whole;
      return;
    }
    if (own_element) {
      if (access.write == WriteAccess::None) access.write = WriteAccess::Partitioned;
      return;
    }
    std::string index = induction_ ? induction_->getNameAsString() : "i";
    const bool rows = partitioned && !(partition->row_length.invariant.empty() && partition->row_length.constant == 1);
    error(where, "parallel_for '" + block_.name + "' " +
                     (use == Use::Bind ? "binds a non-const reference or pointer to" : "writes") + " state field '" +
                     model.name + "' " +
                     (rows          ? "at a place other than its own row " + index + " (" + model.name + "[" + index +
                                          " * " + partition->spelled_length + " + j])"
                      : partitioned ? "at an element other than [" + index + "]"
                      : indexed     ? "at an index that is not its induction variable '" + index + "'" +
                                      (not_a_row.empty() ? "" : " (" + not_a_row + ")")
                                    : "as a whole") +
                     "; iterations run at once on different nodes, so a write must go to " + model.name +
                     "[" + index + "] (or a member or row of it" +
                     (indexed && !partitioned ? ", or row " + index + " of a flat array, " + model.name + "[" + index +
                                                    " * n + j] in a loop keeping 0 <= j < n"
                                              : "") +
                     "), or the field must be listed in "
                     "reduce(" + mssp::spelling(target && extremumUpdate(target, ReduceOp::Max)   ? ReduceOp::Max
                                                  : target && extremumUpdate(target, ReduceOp::Min) ? ReduceOp::Min
                                                                                                     : ReduceOp::Sum) +
                     ": " + model.name + ")");
  }

  /// The row length the runtime's access gets: a constant, or computed by the master at issue,
  /// which then computes every offset of the field too (its halo holds both).
  void setRowLength(FieldAccess& access, const Offset& length) {
    if (length.invariant.empty()) {
      access.row_length = length.constant;
      return;
    }
    access.row_length_at_issue = length.text();
    offset_fields_.insert(length.fields.begin(), length.fields.end());
  }

  /// `target = std::max(target, x)` (std::fmax, fmax, either argument order) for Max, min alike,
  /// or `target = x` guarded by `if (x > target)` (`target < x`, `>=`, `<=`; reversed for Min):
  /// a running extremum, which a partial started from the identity computes exactly.
  bool extremumUpdate(const clang::Expr* target, ReduceOp op) const {
    auto* assignment = llvm::dyn_cast_or_null<clang::BinaryOperator>(uses_.parentStatement(target));
    if (!assignment || assignment->getOpcode() != clang::BO_Assign ||
        assignment->getLHS()->IgnoreParens() != target->IgnoreParens())
      return false;
    const std::string written = text(target);
    if (auto* call = llvm::dyn_cast<clang::CallExpr>(assignment->getRHS()->IgnoreParenImpCasts()))
      if (isExtremumCall(call, op))
        return text(call->getArg(0)) == written || text(call->getArg(1)) == written;
    const clang::IfStmt* guard = guardOf(assignment);
    return guard && guardCompares(guard, written, text(assignment->getRHS()), op);
  }

  /// A read of a reduce(max/min) field inside its own running-extremum update: an argument of
  /// the std::max call, or an operand of the guarding comparison.
  bool readInExtremumUpdate(const clang::Expr* read, ReduceOp op) const {
    const std::string name = text(read);
    for (const clang::Stmt* at = uses_.parentStatement(read); at && at != region_; at = uses_.parentStatement(at)) {
      const clang::Stmt* update = nullptr;  // the statement that would assign what is read
      if (auto* call = llvm::dyn_cast<clang::CallExpr>(at)) {
        if (!isExtremumCall(call, op)) return false;
        update = uses_.parentStatement(call);  // through the casts of std::max's const T& result
        while (update && (llvm::isa<clang::ImplicitCastExpr>(update) || llvm::isa<clang::ParenExpr>(update)))
          update = uses_.parentStatement(update);
      } else if (auto* guard = llvm::dyn_cast<clang::IfStmt>(at)) {
        update = guard->getThen();
        if (auto* block = llvm::dyn_cast<clang::CompoundStmt>(update); block && block->size() == 1) update = block->body_front();
      } else {
        continue;
      }
      auto* assignment = llvm::dyn_cast_or_null<clang::BinaryOperator>(update);
      return assignment && assignment->getOpcode() == clang::BO_Assign && text(assignment->getLHS()) == name &&
             extremumUpdate(assignment->getLHS(), op);
    }
    return false;
  }

  static bool isExtremumCall(const clang::CallExpr* call, ReduceOp op) {
    const clang::FunctionDecl* callee = call->getDirectCallee();
    if (!callee || call->getNumArgs() != 2 || !callee->getIdentifier()) return false;
    const llvm::StringRef name = callee->getName();
    return op == ReduceOp::Max ? name == "max" || name == "fmax" : name == "min" || name == "fmin";
  }

  /// The `if` (without else) whose only statement is `assignment`.
  const clang::IfStmt* guardOf(const clang::BinaryOperator* assignment) const {
    const clang::Stmt* up = uses_.parentStatement(assignment);
    if (auto* block = llvm::dyn_cast_or_null<clang::CompoundStmt>(up)) {
      if (block->size() != 1) return nullptr;
      up = uses_.parentStatement(block);
    }
    auto* guard = llvm::dyn_cast_or_null<clang::IfStmt>(up);
    return guard && !guard->getElse() && !guard->getInit() && !guard->getConditionVariable() ? guard : nullptr;
  }

  bool guardCompares(const clang::IfStmt* guard, const std::string& target, const std::string& value, ReduceOp op) const {
    auto* compare = llvm::dyn_cast<clang::BinaryOperator>(guard->getCond()->IgnoreParenImpCasts());
    if (!compare) return false;
    const std::string left = text(compare->getLHS()), right = text(compare->getRHS());
    const auto opcode = compare->getOpcode();
    const bool greater = opcode == clang::BO_GT || opcode == clang::BO_GE;
    const bool less = opcode == clang::BO_LT || opcode == clang::BO_LE;
    // Max: value > target or target < value; Min: value < target or target > value.
    const bool value_wins = (op == ReduceOp::Max) ? ((greater && left == value && right == target) ||
                                                     (less && left == target && right == value))
                                                  : ((less && left == value && right == target) ||
                                                     (greater && left == target && right == value));
    return value_wins;
  }

  std::string text(const clang::Expr* expression) const {
    return context_.sourceText(expression->IgnoreParenImpCasts()->getSourceRange());
  }

  void error(clang::SourceLocation where, const std::string& message) {
    context_.reporter.error(where, message);
    for (auto it = call_sites_.rbegin(); it != call_sites_.rend(); ++it)
      context_.reporter.note((*it)->getBeginLoc(), "reached from this call");
  }

  void call(const clang::CallExpr* call) {
    if (const clang::FunctionDecl* callee = call->getDirectCallee()) enter(callee, call->getBeginLoc());
  }

  /// Follows a call into the user's code to find recursion reachable from the block.
  void enter(const clang::FunctionDecl* callee, clang::SourceLocation where) {
    if (!callee) return;
    const clang::FunctionDecl* definition = callee->getDefinition();
    if (!definition || !definition->hasBody() || !context_.inUserCode(definition->getLocation())) return;
    if (std::find(chain_.begin(), chain_.end(), definition) != chain_.end()) {
      if (!recursion_reported_) {
        std::string cycle;
        bool in_cycle = false;
        for (const clang::FunctionDecl* function : chain_) {
          if (function == definition) in_cycle = true;
          if (in_cycle) cycle += function->getNameAsString() + " -> ";
        }
        cycle += definition->getNameAsString();
        context_.reporter.error(where, std::string(mssp::spelling(block_.kind)) + " '" + block_.name +
                                           "' reaches recursion (" + cycle + "); the master restarts work "
                                           "from stable points and blocks run to completion on a slave, so "
                                           "code reachable from a block may not recurse: rewrite it as a loop");
        context_.reporter.note(directive_.loc, "block declared here");
        recursion_reported_ = true;
      }
      return;
    }
    if (explored_.count(definition)) return;
    explored_.insert(definition);
    chain_.push_back(definition);
    Walker walker(*this, /*top_level=*/false, /*accesses=*/false);
    walker.TraverseStmt(definition->getBody());
    chain_.pop_back();
  }

  ProgramContext& context_;
  BlockModel& block_;
  const Directive& directive_;
  const clang::Stmt* region_ = nullptr;
  const CountedLoop* loop_;          // a parallel_for's, or null
  const clang::VarDecl* induction_;  // loop_'s variable, or null
  UseClassifier uses_;
  std::map<int, ReduceOp> reduced_;  // reduce() fields and their operations
  std::set<int> constant_offsets_;  // fields read at a constant offset: offset_min/max are set
  std::vector<const clang::Stmt*> swap_statements_;  // of block_.swaps
  std::set<int> offset_fields_;     // state fields read by loop-invariant offsets
  std::set<int> scratch_reported_;  // scratch fields written whole: one error each
  std::set<const clang::ValueDecl*> aliases_;
  std::map<const clang::ParmVarDecl*, int> field_aliases_;  // a helper's parameter -> the field it is bound to
  std::map<const clang::ParmVarDecl*, const clang::Expr*> bindings_;  // while walking a helper: its arguments
  std::set<const clang::FunctionDecl*> following_;  // the helpers being walked
  std::vector<const clang::CallExpr*> call_sites_;
  std::map<int, FieldAccess> accesses_;
  std::map<int, PartitionedIndex> row_lengths_;  // fields indexed as rows of a flat array (or f[i]: 1)
  std::set<int> locals_;
  bool uses_state_ = false;
  std::vector<const clang::FunctionDecl*> chain_;
  std::set<const clang::FunctionDecl*> explored_;
  bool recursion_reported_ = false;
};

}  // namespace

bool analyzeBlock(ProgramContext& context, const clang::Stmt* statement, BlockModel& block) {
  const Directive& directive = *context.block_directives.at(statement);
  const clang::Stmt* region = statement;
  CountedLoop loop;
  if (block.kind == BlockKind::ParallelFor) {
    auto* for_loop = llvm::cast<clang::ForStmt>(statement);
    if (!matchCountedLoop(for_loop, loop)) {
      // Name the part that is not counted, where it is: `!=` is the common one.
      auto* condition = llvm::dyn_cast_or_null<clang::BinaryOperator>(for_loop->getCond());
      const bool not_equal = condition && condition->getOpcode() == clang::BO_NE;
      context.reporter.error(not_equal ? condition->getOperatorLoc() : statement->getBeginLoc(),
                             "parallel_for '" + block.name + "' must be a counted loop 'for (int i = A; "
                             "i < B; ++i)' (or 'i <= B', 'i++', 'i += 1'), so that its iterations can be "
                             "cut into chunks" +
                                 std::string(not_equal ? "; its condition uses '!=': write 'i < B'" : ""));
      return false;
    }
    region = for_loop->getBody();
    block.induction_variable = loop.variable->getNameAsString();
    block.induction_type = loop.variable->getType().getUnqualifiedType().getAsString(context.ast.getPrintingPolicy());
  } else if (block.kind == BlockKind::SequentialFor) {
    region = llvm::isa<clang::ForStmt>(statement) ? llvm::cast<clang::ForStmt>(statement)->getBody()
                                                 : llvm::cast<clang::WhileStmt>(statement)->getBody();
  }
  block.body = context.sourceText(region->getSourceRange());
  // A statement such as `x = 1;` ends before its semicolon in the AST.
  if (auto after = clang::Lexer::findNextToken(region->getEndLoc(), context.sources(), context.ast.getLangOpts()))
    if (after->is(clang::tok::semi) && !llvm::isa<clang::CompoundStmt>(region)) block.body += ";";
  block.body_place = context.places.place(region->getBeginLoc());
  {
    const clang::SourceManager& sources = context.sources();
    clang::SourceLocation begin = sources.getExpansionLoc(region->getBeginLoc());
    llvm::StringRef buffer = sources.getBufferData(sources.getFileID(begin));
    unsigned offset = sources.getFileOffset(begin);
    while (offset > 0 && buffer[offset - 1] != '\n') --offset;
    while (offset < buffer.size() && buffer[offset] == ' ') ++offset, ++block.body_indent;
  }

  for (const ReduceName& name : directive.reduce) {
    int field = context.fieldIndex(name.name);
    const std::string op = mssp::spelling(name.op);
    if (field < 0) {
      context.reporter.error(name.loc, "reduce() names '" + name.name + "', which is not a field of the state struct '" +
                                           context.model.state.type + "'");
    } else if (!context.model.state.fields[field].reducible) {
      context.reporter.error(name.loc, "reduce(" + op + ") field '" + name.name + "' has type " +
                                           context.model.state.fields[field].type + "; reduce(" + op +
                                           ") combines arithmetic scalars, arrays and vectors of them "
                                           "element by element");
    } else if (auto named = context.reduce_op_named.find(field);
               named != context.reduce_op_named.end() && context.model.state.fields[field].reduce_op != name.op) {
      context.reporter.error(name.loc, "reduce(" + op + ") names '" + name.name + "', which another loop reduces with " +
                                           mssp::spelling(context.model.state.fields[field].reduce_op) +
                                           "; a field is reduced one way throughout the program: use a field for each");
      context.reporter.note(named->second, "reduced this way here");
    } else if (context.model.state.fields[field].scratch) {
      context.reporter.error(name.loc, "reduce(" + op + ") names scratch field '" + name.name + "'; the master adds the "
                                           "partial sums of a reduction, so its result would have to come back "
                                           "to the master, while a scratch field's rows stay on the slaves: "
                                           "reduce into a field that is not scratch, or remove '" + name.name +
                                           "' from the program's scratch()");
    } else {
      context.model.state.fields[field].reduce_op = name.op;
      context.reduce_op_named.emplace(field, name.loc);
    }
  }
  for (const SpeculateClause& clause : directive.speculate) {
    int field = context.fieldIndex(clause.field.name);
    if (field < 0) {
      context.reporter.error(clause.field.loc, "speculate() names '" + clause.field.name +
                                                   "', which is not a field of the state struct '" +
                                                   context.model.state.type + "'; name a state field the block reads");
    } else if (!context.model.state.fields[field].arithmetic_scalar) {
      context.reporter.error(clause.field.loc, "speculate() names '" + clause.field.name + "' of type " +
                                                   context.model.state.fields[field].type +
                                                   "; only arithmetic scalar fields can be predicted");
    } else {
      block.speculate.push_back({field, clause.predictor, {}});
    }
  }
  if (context.reporter.failed()) return false;

  BlockAnalyzer analyzer(context, block, directive, block.kind == BlockKind::ParallelFor ? &loop : nullptr);
  analyzer.analyzeRegion(region);
  analyzer.finish();
  if (context.reporter.failed()) return false;
  // The renamed swaps leave the body as blanks, so its lines and columns stay the source's.
  const TextRange body_range = context.textRange(region->getSourceRange());
  for (const clang::Stmt* swap : analyzer.swapStatements()) {
    TextRange range = context.textRange(swap->getSourceRange());
    auto semicolon = clang::Lexer::findNextToken(swap->getEndLoc(), context.sources(), context.ast.getLangOpts());
    if (semicolon && semicolon->is(clang::tok::semi))
      range.length = context.sources().getFileOffset(semicolon->getEndLoc()) - range.offset;
    for (unsigned at = range.offset - body_range.offset, end = at + range.length; at < end && at < block.body.size(); ++at)
      if (block.body[at] != '\n') block.body[at] = ' ';
  }

  for (const Speculation& speculation : block.speculate) {
    auto access = std::find_if(block.accesses.begin(), block.accesses.end(),
                               [&](const FieldAccess& a) { return a.field == speculation.field; });
    if (access == block.accesses.end() || !access->reads()) {
      const SpeculateClause& clause = *std::find_if(
          directive.speculate.begin(), directive.speculate.end(), [&](const SpeculateClause& c) {
            return c.field.name == context.model.state.fields[speculation.field].name;
          });
      context.reporter.error(clause.field.loc, "speculate() names '" + clause.field.name + "', which " +
                                                   std::string(mssp::spelling(block.kind)) + " '" + block.name +
                                                   "' never reads; speculate() lists inputs of the block");
    }
  }
  for (const NameRef& name : directive.reduce) {
    int field = context.fieldIndex(name.name);
    auto access = std::find_if(block.accesses.begin(), block.accesses.end(),
                               [&](const FieldAccess& a) { return a.field == field; });
    if (access == block.accesses.end())
      context.reporter.error(name.loc, "reduce() names '" + name.name + "', which parallel_for '" + block.name +
                                           "' never adds to; remove it from reduce()");
  }
  return !context.reporter.failed();
}

}  // namespace msspc
