// The program function becomes the master's restartable state machine: its locals become
// members of a trivially copyable Frame, its control flow explicit pc states, its blocks
// Issue events. Every statement outside a block must be control flow over locals.
#include "Analysis.h"
#include "HiddenStateFunctions.h"

#include "clang/AST/RecursiveASTVisitor.h"

#include <algorithm>

namespace msspc {
namespace {

class Lowering {
 public:
  explicit Lowering(ProgramContext& context) : context_(context), model_(context.model) {}

  bool run() {
    current_ = newState();
    lowerStatement(context_.program->getBody());
    MasterOp done;
    done.kind = MasterOp::Done;
    transfer(done);
    simplifyMachine();
    markPredictedBranches();
    warnSpeculationsThatCannotFire();
    return !context_.reporter.failed();
  }

 private:
  struct Loop {
    int break_target;
    int continue_target;
  };

  int newState() {
    int pc = static_cast<int>(model_.machine.size());
    model_.machine.push_back({pc, {}});
    return pc;
  }

  /// Appends to the current state; a second event starts a new state, because a step call
  /// runs at most one event (the runtime restarts a state from its beginning).
  void add(MasterOp op) {
    if (current_ < 0) current_ = newState();  // code after break, continue or return
    // Done too: the call that ends the program raises no event of its own.
    if (op.isEvent() || op.kind == MasterOp::Done) {
      for (const MasterOp& existing : model_.machine[current_].ops)
        if (existing.isEvent()) {
          int next = newState();
          jump(next);
          current_ = next;
          break;
        }
    }
    model_.machine[current_].ops.push_back(std::move(op));
  }

  void transfer(MasterOp op) {
    add(std::move(op));
    current_ = -1;
  }

  void jump(int target) {
    MasterOp op;
    op.kind = MasterOp::Jump;
    op.target = target;
    model_.machine[current_].ops.push_back(op);
  }

  void jumpTo(int target) {
    MasterOp op;
    op.kind = MasterOp::Jump;
    op.target = target;
    transfer(op);
  }

  void lowerStatement(const clang::Stmt* statement) {
    if (!statement) return;
    auto annotated = context_.block_directives.find(statement);
    if (annotated != context_.block_directives.end()) {
      lowerBlock(statement, *annotated->second);
      return;
    }
    if (auto* compound = llvm::dyn_cast<clang::CompoundStmt>(statement)) {
      for (const clang::Stmt* child : compound->body()) lowerStatement(child);
    } else if (llvm::isa<clang::NullStmt>(statement)) {
    } else if (auto* attributed = llvm::dyn_cast<clang::AttributedStmt>(statement)) {
      lowerStatement(attributed->getSubStmt());  // [[fallthrough]];
    } else if (auto* declaration = llvm::dyn_cast<clang::DeclStmt>(statement)) {
      lowerDeclaration(declaration);
    } else if (auto* expression = llvm::dyn_cast<clang::Expr>(statement)) {
      lowerLocalUpdate(expression);
    } else if (auto* branch = llvm::dyn_cast<clang::IfStmt>(statement)) {
      lowerIf(branch);
    } else if (auto* loop = llvm::dyn_cast<clang::WhileStmt>(statement)) {
      lowerLoop(nullptr, loop->getCond(), nullptr, loop->getBody(), "while", loop->getConditionVariable());
    } else if (auto* loop = llvm::dyn_cast<clang::ForStmt>(statement)) {
      lowerLoop(loop->getInit(), loop->getCond(), loop->getInc(), loop->getBody(), "for",
                loop->getConditionVariable());
    } else if (auto* loop = llvm::dyn_cast<clang::DoStmt>(statement)) {
      lowerDo(loop);
    } else if (auto* selection = llvm::dyn_cast<clang::SwitchStmt>(statement)) {
      lowerSwitch(selection);
    } else if (llvm::isa<clang::CXXForRangeStmt>(statement)) {
      context_.reporter.error(statement->getBeginLoc(),
                              "a range-for in the program function, outside any block; the master keeps the "
                              "program function's locals as values it can checkpoint, and a range-for's "
                              "variable and iterators point into the container: put the whole loop in a "
                              "'#pragma mssp block' (inside a block it is an ordinary loop), or, to issue "
                              "blocks from it, count an index: 'for (std::size_t k = 0; k < s.v.size(); ++k)'");
    } else if (llvm::isa<clang::BreakStmt>(statement) || llvm::isa<clang::ContinueStmt>(statement)) {
      const Loop& loop = loops_.back();  // clang guarantees an enclosing loop or switch
      jumpTo(llvm::isa<clang::BreakStmt>(statement) ? loop.break_target : loop.continue_target);
    } else if (auto* exit = llvm::dyn_cast<clang::ReturnStmt>(statement)) {
      if (exit->getRetValue()) {
        outsideBlock(statement, "a return with a value");
        return;
      }
      MasterOp done;
      done.kind = MasterOp::Done;
      done.place = context_.places.place(statement->getBeginLoc());
      transfer(done);
    } else {
      outsideBlock(statement, "this statement");
    }
  }

  void outsideBlock(const clang::Stmt* statement, const std::string& what) {
    context_.reporter.error(statement->getBeginLoc(),
                            what + " is outside any block in the program function; the program function "
                            "holds only control flow (if, switch, for, while, do over locals and state scalars), "
                            "locals and blocks: put it in a '#pragma mssp block', or move it out of the "
                            "program function");
  }

  /// A local of the program function: a member of the Frame, checkpointed on branches.
  void registerLocal(const clang::VarDecl* variable) {
    clang::QualType type = variable->getType();
    if (variable->isStaticLocal() || type->isReferenceType() || type->isPointerType() ||
        !type.isTriviallyCopyableType(context_.ast) || type->isArrayType()) {
      context_.reporter.error(variable->getLocation(),
                              "local '" + variable->getNameAsString() + "' of the program function has type " +
                                  type.getAsString(context_.ast.getPrintingPolicy()) +
                                  "; locals are checkpointed by the master and travel to slaves, so they "
                                  "must be trivially copyable values (no pointers, references, arrays or "
                                  "static storage): keep larger data in the state");
      return;
    }
    if (type->getContainedAutoType()) type = type.getCanonicalType();
    FrameVariable frame;
    frame.name = variable->getNameAsString();
    frame.frame_name = frame.name;
    for (int suffix = 2; usedFrameName(frame.frame_name); ++suffix)
      frame.frame_name = frame.name + "_" + std::to_string(suffix);
    frame.type = type.getUnqualifiedType().getAsString(context_.ast.getPrintingPolicy());
    frame.place = context_.places.place(variable->getLocation());
    context_.frame_slots[variable] = static_cast<int>(model_.frame.size());
    model_.frame.push_back(frame);
  }

  bool usedFrameName(const std::string& name) const {
    if (name == "pc") return true;
    for (const FrameVariable& variable : model_.frame)
      if (variable.frame_name == name) return true;
    return false;
  }

  void lowerDeclaration(const clang::DeclStmt* declaration) {
    for (const clang::Decl* declared : declaration->decls()) {
      auto* variable = llvm::dyn_cast<clang::VarDecl>(declared);
      if (!variable) continue;  // a local type or alias: nothing to run
      registerLocal(variable);
      if (context_.reporter.failed() || !variable->getInit()) continue;
      const clang::Expr* init = variable->getInit();
      if (!checkMasterExpression(init)) continue;
      readState(init);
      MasterOp assign;
      assign.kind = MasterOp::Assign;
      assign.place = context_.places.place(variable->getLocation());
      assign.text = "mssp_frame." + model_.frame[context_.frame_slots.at(variable)].frame_name + " = " +
                    context_.frameText(init) + ";";
      assign.names_state = context_.namesIn(init).state;
      add(assign);
    }
  }

  /// The master reads state fields only once their producers have committed.
  void readState(const clang::Expr* expression) {
    std::vector<int> fields = fieldsReadBy(context_, expression);
    if (fields.empty() || !checkNoScratch(expression, fields)) return;
    MasterOp wait;
    wait.kind = MasterOp::WaitFor;
    wait.fields = fields;
    wait.place = context_.places.place(expression->getBeginLoc());
    add(wait);
  }

  bool isLocal(const clang::Expr* expression) const {
    auto* reference = llvm::dyn_cast<clang::DeclRefExpr>(expression->IgnoreParenImpCasts());
    auto* variable = reference ? llvm::dyn_cast<clang::VarDecl>(reference->getDecl()) : nullptr;
    return variable && context_.frame_slots.count(variable);
  }

  /// `i += 2;`, `++round;`, `x = s.total;`: control-flow bookkeeping on locals.
  void lowerLocalUpdate(const clang::Expr* expression) {
    if (auto swap = matchFieldSwap(context_, expression)) {  // double buffering: a rename, not a write
      addSwap(*swap);
      return;
    }
    const clang::Expr* target = nullptr;
    if (auto* binary = llvm::dyn_cast<clang::BinaryOperator>(expression->IgnoreParens()))
      if (binary->isAssignmentOp()) target = binary->getLHS();
    if (auto* unary = llvm::dyn_cast<clang::UnaryOperator>(expression->IgnoreParens()))
      if (unary->isIncrementDecrementOp()) target = unary->getSubExpr();
    auto* assigned = llvm::dyn_cast<clang::CXXOperatorCallExpr>(expression->IgnoreParenImpCasts());
    if (assigned && assigned->isAssignmentOp()) target = assigned->getArg(0);  // s.v = ... of a class type
    if (!target || !isLocal(target)) {
      auto* call = assigned && assigned->isAssignmentOp() ? nullptr : llvm::dyn_cast<clang::CallExpr>(expression->IgnoreParenImpCasts());
      const clang::FunctionDecl* callee = call ? call->getDirectCallee() : nullptr;
      const std::vector<int> written = target ? fieldsReadBy(context_, target) : std::vector<int>{};
      outsideBlock(expression, callee ? "this call of '" + callee->getNameAsString() + "'"
                               : written.size() == 1 ? "this write of state field '" + model_.state.fields[written[0]].name +
                                                           "' (state is written only by blocks)"
                                                     : "this expression");
      return;
    }
    if (!checkMasterExpression(expression)) return;
    readState(expression);
    MasterOp assign;
    assign.kind = MasterOp::Assign;
    assign.place = context_.places.place(expression->getBeginLoc());
    assign.text = context_.frameText(expression) + ";";
    assign.names_state = context_.namesIn(expression).state;
    add(assign);
  }

  /// The master may evaluate a condition or initialiser again after a restart: it may call
  /// only pure functions and write only locals.
  bool checkMasterExpression(const clang::Expr* expression) {
    class Checker : public clang::RecursiveASTVisitor<Checker> {
     public:
      explicit Checker(Lowering& lowering) : lowering_(lowering) {}
      bool VisitCallExpr(clang::CallExpr* call) {
        const clang::FunctionDecl* callee = call->getDirectCallee();
        if (callee && lowering_.context_.isPureFunction(callee)) return true;
        ok = false;
        if (const HiddenStateFunction* hidden = findHiddenStateFunction(callee)) {
          lowering_.context_.reporter.error(
              call->getBeginLoc(), "the program function's control flow calls '" +
                                       nameWithoutInlineNamespaces(callee) + "', which " +
                                       hiddenStateReason(hidden->kind) + "; the master may evaluate this "
                                       "expression again after a misprediction: " + hiddenStateFix(hidden->kind));
          return true;
        }
        lowering_.context_.reporter.error(
            call->getBeginLoc(), "the program function's control flow calls '" +
                                     (callee ? callee->getNameAsString() : std::string("a function pointer")) +
                                     "', which msspc cannot prove pure; the master may evaluate this "
                                     "expression again after a misprediction: mark the function "
                                     "'#pragma mssp pure' if it writes nothing, or call it in a block");
        return true;
      }
      bool VisitBinaryOperator(clang::BinaryOperator* binary) {
        if (binary->isAssignmentOp() && !lowering_.isLocal(binary->getLHS())) bad(binary);
        return true;
      }
      bool VisitUnaryOperator(clang::UnaryOperator* unary) {
        if (unary->isIncrementDecrementOp() && !lowering_.isLocal(unary->getSubExpr())) bad(unary);
        return true;
      }
      bool ok = true;

     private:
      void bad(const clang::Expr* expression) {
        lowering_.context_.reporter.error(expression->getBeginLoc(),
                                          "the program function's control flow writes something other "
                                          "than a local; state is written only by blocks: move the write "
                                          "into a '#pragma mssp block'");
        ok = false;
      }
      Lowering& lowering_;
    };
    Checker checker(*this);
    checker.TraverseStmt(const_cast<clang::Expr*>(expression));
    return checker.ok;
  }

  /// The master never holds the rows of a scratch field, so its control flow (conditions,
  /// initialisers, loop bounds) may not read one.
  bool checkNoScratch(const clang::Expr* expression, const std::vector<int>& fields) {
    bool ok = true;
    for (int field : fields) {
      const StateField& model = model_.state.fields[field];
      if (!model.scratch) continue;
      context_.reporter.error(scratchUse(expression, field),
                              "the program function's control flow reads scratch field '" + model.name +
                                  "'; its rows stay on the slaves that wrote them and the master does not "
                                  "hold them: compute what the master needs in a block into a field that is "
                                  "not scratch (a count, a flag), or remove '" + model.name +
                                  "' from the program's scratch()");
      ok = false;
    }
    return ok;
  }

  /// Where `expression` names `field` through the state parameter (its start when it
  /// reaches the field only through the whole state, `f(s)`).
  clang::SourceLocation scratchUse(const clang::Expr* expression, int field) const {
    class Finder : public clang::RecursiveASTVisitor<Finder> {
     public:
      Finder(const ProgramContext& context, int field) : context_(context), field_(field) {}
      bool VisitMemberExpr(clang::MemberExpr* member) {
        auto* base = llvm::dyn_cast<clang::DeclRefExpr>(member->getBase()->IgnoreParenImpCasts());
        if (!base || base->getDecl() != context_.state_parameter ||
            context_.fieldIndex(llvm::dyn_cast<clang::FieldDecl>(member->getMemberDecl())) != field_)
          return true;
        found = member->getMemberLoc();
        return false;
      }
      clang::SourceLocation found;

     private:
      const ProgramContext& context_;
      int field_;
    };
    Finder finder(context_, field);
    finder.TraverseStmt(const_cast<clang::Expr*>(expression));
    return finder.found.isValid() ? finder.found : expression->getBeginLoc();
  }

  /// Ends the current state with a transfer on `condition`: a runtime branch when it reads
  /// state (the BTB may predict it), a plain test when it reads only locals.
  void branchOn(const clang::Expr* condition, const char* statement, int when_true, int when_false) {
    branchOnText(condition, context_.frameText(condition), condition->getBeginLoc(), statement, when_true, when_false);
  }

  /// The same for a condition the master evaluates as `text`, which reads what `condition`
  /// reads (a switch's `(selector) == (case value)` at the case label `where`).
  void branchOnText(const clang::Expr* condition, const std::string& text, clang::SourceLocation where,
                    const char* statement, int when_true, int when_false) {
    if (!checkMasterExpression(condition)) {
      jumpTo(when_false);
      return;
    }
    MasterOp op;
    op.place = context_.places.place(where);
    op.text = text;
    op.statement = statement;
    ProgramContext::Names names = context_.namesIn(condition);
    op.fields = fieldsReadBy(context_, condition);
    if (!checkNoScratch(condition, op.fields)) {
      jumpTo(when_false);
      return;
    }
    op.target = when_true;
    op.otherwise = when_false;
    if (op.fields.empty()) {
      op.kind = MasterOp::Test;  // evaluated in the step function
      op.names_state = names.state;
    } else {
      op.kind = MasterOp::Branch;  // evaluated in its condition function, which takes the state
      op.names_locals = names.locals;
      op.site = static_cast<int>(model_.branches.size());
      BranchSite site;
      site.site = op.site;
      site.place = op.place;
      site.statement = statement;
      site.fields = op.fields;
      model_.branches.push_back(site);
    }
    transfer(op);
  }

  void lowerIf(const clang::IfStmt* branch) {
    if (branch->getInit() || branch->getConditionVariable() || branch->isConstexpr()) {
      outsideBlock(branch, "an if with an initialiser, a declaration or constexpr");
      return;
    }
    int then_pc = newState();
    int join = newState();
    int else_pc = branch->getElse() ? newState() : join;
    branchOn(branch->getCond(), "if", then_pc, else_pc);
    current_ = then_pc;
    lowerStatement(branch->getThen());
    jumpTo(join);
    if (branch->getElse()) {
      current_ = else_pc;
      lowerStatement(branch->getElse());
      jumpTo(join);
    }
    current_ = join;
  }

  void lowerLoop(const clang::Stmt* init, const clang::Expr* condition, const clang::Expr* increment,
                 const clang::Stmt* body, const char* statement, const clang::VarDecl* condition_variable) {
    if (condition_variable) {
      outsideBlock(body, std::string("a ") + statement + " condition that declares a variable");
      return;
    }
    lowerStatement(init);
    int head = newState();
    int body_pc = newState();
    int next = newState();
    int exit = newState();
    jumpTo(head);
    current_ = head;
    if (condition) branchOn(condition, statement, body_pc, exit);
    else jumpTo(body_pc);
    current_ = body_pc;
    loops_.push_back({exit, next});
    lowerStatement(body);
    loops_.pop_back();
    jumpTo(next);
    current_ = next;
    if (increment) lowerLocalUpdate(increment);
    jumpTo(head);
    current_ = exit;
  }

  /// `switch (x) { case A: ...; break; case B: case C: ...; default: ... }`: the master tests
  /// `x == A`, `x == B`, ... in the order of the labels (each test a branch site, like an
  /// if/else chain), then runs the body from the label it chose, falling through as C++ does;
  /// `break` leaves the switch.
  void lowerSwitch(const clang::SwitchStmt* selection) {
    if (selection->getInit() || selection->getConditionVariable()) {
      outsideBlock(selection, "a switch with an initialiser or a declaration");
      return;
    }
    auto* body = llvm::dyn_cast<clang::CompoundStmt>(selection->getBody());
    std::vector<const clang::SwitchCase*> labels;  // in source order
    if (body)
      for (const clang::Stmt* child : body->body())
        for (auto* label = llvm::dyn_cast<clang::SwitchCase>(child); label;
             label = llvm::dyn_cast<clang::SwitchCase>(label->getSubStmt()))
          labels.push_back(label);
    size_t label_count = 0;
    for (const clang::SwitchCase* label = selection->getSwitchCaseList(); label; label = label->getNextSwitchCase()) {
      ++label_count;
      auto* range = llvm::dyn_cast<clang::CaseStmt>(label);
      if (range && range->caseStmtIsGNURange()) {
        context_.reporter.error(label->getBeginLoc(), "a case range 'case A ... B:' in the program function's "
                                                      "switch; write one label per value, or test the range "
                                                      "with an if");
        return;
      }
    }
    if (!body || label_count != labels.size()) {
      context_.reporter.error(selection->getBeginLoc(),
                              "a switch in the program function whose case labels are not statements of its "
                              "braced body (a label inside a nested statement, or no braces); the master "
                              "runs a switch as a chain of tests: put every label directly in the switch's "
                              "{ }, or write the switch inside a block");
      return;
    }
    const clang::Expr* selector = selection->getCond();
    const int exit = newState();
    std::map<const clang::SwitchCase*, int> label_pc;
    const clang::SwitchCase* default_label = nullptr;
    for (const clang::SwitchCase* label : labels) {
      label_pc[label] = newState();
      if (llvm::isa<clang::DefaultStmt>(label)) default_label = label;
    }
    for (const clang::SwitchCase* label : labels) {
      auto* value = llvm::dyn_cast<clang::CaseStmt>(label);
      if (!value) continue;
      const int next = newState();
      branchOnText(selector, "(" + context_.frameText(selector) + ") == (" + context_.frameText(value->getLHS()) + ")",
                   value->getBeginLoc(), "switch", label_pc[label], next);
      current_ = next;
    }
    jumpTo(default_label ? label_pc[default_label] : exit);
    loops_.push_back({exit, loops_.empty() ? -1 : loops_.back().continue_target});
    for (const clang::Stmt* child : body->body()) {
      const clang::Stmt* statement = child;
      while (auto* label = llvm::dyn_cast<clang::SwitchCase>(statement)) {
        if (current_ >= 0) jumpTo(label_pc[label]);  // falls through into the next label
        current_ = label_pc[label];
        statement = label->getSubStmt();
      }
      lowerStatement(statement);
    }
    loops_.pop_back();
    if (current_ >= 0) jumpTo(exit);
    current_ = exit;
  }

  void lowerDo(const clang::DoStmt* loop) {
    int body_pc = newState();
    int next = newState();
    int exit = newState();
    jumpTo(body_pc);
    current_ = body_pc;
    loops_.push_back({exit, next});
    lowerStatement(loop->getBody());
    loops_.pop_back();
    jumpTo(next);
    current_ = next;
    branchOn(loop->getCond(), "do", body_pc, exit);
    current_ = exit;
  }

  void rejectNestedBlocks(const clang::Stmt* statement, const BlockModel& block) {
    for (const clang::Stmt* child : statement->children()) {
      if (!child) continue;
      auto nested = context_.block_directives.find(child);
      if (nested != context_.block_directives.end()) {
        const char* outer = mssp::spelling(block.kind);
        context_.reporter.error(nested->second->loc,
                                std::string("'") + directiveSpelling(nested->second->kind) + " " +
                                    nested->second->name.name + "' is inside " + outer + " '" + block.name +
                                    "'; a " + outer + "'s body is plain code run on one slave, so it cannot "
                                    "hold blocks: make the outer loop plain control flow of the program "
                                    "function, or merge the inner block into the outer one");
        context_.reporter.note(context_.block_directives.at(block_statement_)->loc, std::string(outer) + " '" + block.name + "' is here");
      }
      rejectNestedBlocks(child, block);
    }
  }

  void lowerBlock(const clang::Stmt* statement, const Directive& directive) {
    BlockModel block;
    block.id = static_cast<int>(model_.blocks.size());
    block.name = directive.name.name;
    block.kind = directive.kind == Directive::ParallelFor     ? BlockKind::ParallelFor
                 : directive.kind == Directive::SequentialFor ? BlockKind::SequentialFor
                                                              : BlockKind::Block;
    block.place = context_.places.place(directive.hash);
    block.chunk = directive.chunk;
    for (const BlockModel& other : model_.blocks)
      if (other.name == block.name) {
        context_.reporter.error(directive.name.loc, "a second block named '" + block.name +
                                                        "'; block names identify blocks in the runtime's "
                                                        "tables and traces: rename one");
        return;
      }
    block_statement_ = statement;
    rejectNestedBlocks(statement, block);
    if (context_.reporter.failed()) return;

    if (block.kind == BlockKind::SequentialFor) {
      lowerSequentialFor(statement, block);
      return;
    }
    if (!analyzeBlock(context_, statement, block)) return;
    MasterOp issue;
    issue.kind = MasterOp::Issue;
    issue.block = block.id;
    issue.place = block.place;
    if (block.kind == BlockKind::ParallelFor) {
      CountedLoop loop;
      matchCountedLoop(llvm::cast<clang::ForStmt>(statement), loop);
      if (!checkMasterExpression(loop.first) || !checkMasterExpression(loop.bound)) return;
      readState(loop.first);
      readState(loop.bound);
      if (!block.offset_fields.empty()) {  // f[i - s.n]: the master computes the halo
        MasterOp wait;
        wait.kind = MasterOp::WaitFor;
        wait.fields = block.offset_fields;
        wait.place = block.place;
        add(wait);
      }
      issue.lo = context_.frameText(loop.first);
      issue.hi = context_.frameText(loop.bound);
      issue.names_state = context_.namesIn(loop.first).state || context_.namesIn(loop.bound).state ||
                          !block.offset_fields.empty();
      if (loop.inclusive) issue.hi = "(" + issue.hi + ") + 1";
    }
    block_directives_.push_back(&directive);
    const std::vector<FieldSwap> swaps = block.swaps;
    // A block that only swapped fields has nothing left to run: the renames are all it does.
    const bool only_swaps = !swaps.empty() && block.accesses.empty() &&
                            block.body.find_first_not_of(" \t\n{};") == std::string::npos;
    model_.blocks.push_back(std::move(block));
    if (!only_swaps) add(issue);
    for (const FieldSwap& swap : swaps) addSwap(swap);
  }

  /// The master renames the two fields once every older instance has committed.
  void addSwap(const FieldSwap& swap) {
    MasterOp op;
    op.kind = MasterOp::Swap;
    op.fields = {swap.first, swap.second};
    op.place = swap.place;
    add(op);
  }

  /// Each iteration is one instance, issued after the previous one has committed: the loop
  /// head waits for the fields the body writes before it tests the condition.
  void lowerSequentialFor(const clang::Stmt* statement, BlockModel& block) {
    const clang::Stmt* init = nullptr;
    const clang::Expr* condition = nullptr;
    const clang::Expr* increment = nullptr;
    const char* word = "while";
    if (auto* loop = llvm::dyn_cast<clang::ForStmt>(statement)) {
      init = loop->getInit();
      condition = loop->getCond();
      increment = loop->getInc();
      word = "for";
      if (loop->getConditionVariable()) {
        outsideBlock(statement, "a sequential_for condition that declares a variable");
        return;
      }
    } else if (llvm::cast<clang::WhileStmt>(statement)->getConditionVariable()) {
      outsideBlock(statement, "a sequential_for condition that declares a variable");
      return;
    } else {
      condition = llvm::cast<clang::WhileStmt>(statement)->getCond();
    }
    lowerStatement(init);  // the loop variable is a local the instances read
    if (!analyzeBlock(context_, statement, block)) return;
    int head = newState();
    int body_pc = newState();
    int exit = newState();
    jumpTo(head);
    current_ = head;
    std::vector<int> written;
    for (const FieldAccess& access : block.accesses)
      if (access.write != WriteAccess::None) written.push_back(access.field);
    if (!written.empty()) {
      MasterOp wait;
      wait.kind = MasterOp::WaitFor;
      wait.fields = written;
      wait.place = block.place;
      add(wait);
    }
    if (condition) branchOn(condition, word, body_pc, exit);
    else jumpTo(body_pc);
    current_ = body_pc;
    MasterOp issue;
    issue.kind = MasterOp::Issue;
    issue.block = block.id;
    issue.place = block.place;
    block_directives_.push_back(context_.block_directives.at(statement));
    model_.blocks.push_back(std::move(block));
    add(issue);
    if (increment) lowerLocalUpdate(increment);
    jumpTo(head);
    current_ = exit;
  }

  /// Threads jumps through states that only jump, drops states nothing reaches and
  /// numbers the rest from the entry (a new Frame starts at pc 0).
  void simplifyMachine() {
    std::vector<PcState>& machine = model_.machine;
    auto resolve = [&](int pc) {
      for (size_t hops = 0; hops < machine.size(); ++hops) {
        const std::vector<MasterOp>& ops = machine[pc].ops;
        if (ops.size() != 1 || ops[0].kind != MasterOp::Jump) break;
        pc = ops[0].target;
      }
      return pc;
    };
    for (PcState& state : machine)
      for (MasterOp& op : state.ops) {
        if (op.target >= 0) op.target = resolve(op.target);
        if (op.otherwise >= 0) op.otherwise = resolve(op.otherwise);
      }
    int entry = resolve(0);
    // Depth first from the entry, the taken side of a branch first: the states read in
    // the order the program runs them.
    std::vector<int> number(machine.size(), -1);
    int next = 0;
    std::vector<int> pending = {entry};
    while (!pending.empty()) {
      int pc = pending.back();
      pending.pop_back();
      if (number[pc] >= 0) continue;
      number[pc] = next++;
      const std::vector<MasterOp>& ops = machine[pc].ops;
      for (auto op = ops.rbegin(); op != ops.rend(); ++op) {
        if (op->otherwise >= 0) pending.push_back(op->otherwise);
        if (op->target >= 0) pending.push_back(op->target);
      }
    }
    std::vector<PcState> simplified(next);
    for (size_t pc = 0; pc < machine.size(); ++pc) {
      if (number[pc] < 0) continue;
      PcState state = machine[pc];
      state.pc = number[pc];
      for (MasterOp& op : state.ops) {
        if (op.target >= 0) op.target = number[op.target];
        if (op.otherwise >= 0) op.otherwise = number[op.otherwise];
      }
      simplified[state.pc] = std::move(state);
    }
    machine = std::move(simplified);
  }

  void markPredictedBranches() {
    for (BranchSite& site : model_.branches)
      for (const BlockModel& block : model_.blocks)
        for (const FieldAccess& access : block.accesses)
          for (int field : site.fields)
            if (access.field == field && access.write != WriteAccess::None) site.predicted = true;
  }

  /// A speculate() input the master always holds committed when it issues the block: it
  /// waited for the field in the straight line of states just before the issue (a loop bound,
  /// a halo offset or a local's initialiser read it), or the issue comes first in the program.
  void warnSpeculationsThatCannotFire() {
    const std::vector<PcState>& machine = model_.machine;
    std::vector<std::vector<int>> predecessors(machine.size());
    for (const PcState& state : machine)
      for (const MasterOp& op : state.ops)
        for (int next : {op.target, op.otherwise})
          if (next >= 0) predecessors[next].push_back(state.pc);
    for (const PcState& state : machine)
      for (const MasterOp& op : state.ops) {
        if (op.kind != MasterOp::Issue || model_.blocks[op.block].speculate.empty()) continue;
        std::map<int, SourcePlace> waited;  // field -> where the master waits for it
        bool first_thing = false;
        for (int pc = state.pc;;) {
          if (pc == 0 && predecessors[pc].empty()) {
            first_thing = true;
            break;
          }
          if (predecessors[pc].size() != 1) break;
          const PcState& before = machine[predecessors[pc][0]];
          if (before.ops.empty() || before.ops.back().kind != MasterOp::Jump) break;
          auto event = std::find_if(before.ops.begin(), before.ops.end(), [](const MasterOp& o) { return o.isEvent(); });
          if (event != before.ops.end()) {
            if (event->kind != MasterOp::WaitFor) break;
            for (int field : event->fields) waited.emplace(field, event->place);
          }
          pc = before.pc;
        }
        BlockModel& block = model_.blocks[op.block];
        for (Speculation& speculation : block.speculate) {
          const std::string& name = model_.state.fields[speculation.field].name;
          auto wait = waited.find(speculation.field);
          if (wait != waited.end())
            speculation.never_fires = "the master waits for '" + name + "' to commit at " + wait->second.str() +
                                      ", just before it issues the block (a loop bound, a halo offset or an "
                                      "initialiser reads it), so the block always reads the committed value";
          else if (first_thing)
            speculation.never_fires = "the block is issued first thing in the program function, when no block has "
                                      "run yet, so its inputs are committed";
          if (speculation.never_fires.empty()) continue;
          for (const SpeculateClause& clause : block_directives_[block.id]->speculate)
            if (clause.field.name == name)
              context_.reporter.warning(clause.field.loc, std::string(mssp::spelling(block.kind)) + " '" + block.name +
                                                              "' speculates '" + name + "', which can never fire: " +
                                                              speculation.never_fires + "; remove it from speculate()");
        }
      }
  }

  ProgramContext& context_;
  ProgramModel& model_;
  std::vector<const Directive*> block_directives_;  // by block id
  int current_ = -1;
  std::vector<Loop> loops_;
  const clang::Stmt* block_statement_ = nullptr;
};

}  // namespace

bool lowerProgram(ProgramContext& context) {
  Lowering lowering(context);
  return lowering.run();
}

}  // namespace msspc
