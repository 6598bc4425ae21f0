// The analysis stages over one parsed translation unit and the context they share.
// Each stage reports what it rejects through the Reporter and returns false when the
// program cannot be translated; the driver stops at the first stage that fails.
#pragma once

#include "Directive.h"
#include "Reporter.h"
#include "msspc/ProgramModel.h"

#include "clang/AST/ASTContext.h"
#include "clang/AST/Decl.h"
#include "clang/AST/DeclCXX.h"
#include "clang/Basic/SourceManager.h"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace msspc {

/// Maps clang locations to places whose paths are relative to the source root, so that
/// what msspc writes is the same in every checkout.
class PlaceMapper {
 public:
  PlaceMapper(const clang::SourceManager& sources, std::string root);
  SourcePlace place(clang::SourceLocation where) const;
  std::string relativePath(llvm::StringRef path) const;

 private:
  const clang::SourceManager& sources_;
  std::string root_;
};

struct ProgramContext {
  ProgramContext(clang::ASTContext& ast, Reporter& reporter, const std::string& root,
                 ProgramModel& model)
      : ast(ast), reporter(reporter), places(ast.getSourceManager(), root), model(model) {}

  clang::ASTContext& ast;
  Reporter& reporter;
  PlaceMapper places;
  ProgramModel& model;

  const Directive* state_directive = nullptr;
  const clang::CXXRecordDecl* state = nullptr;
  std::vector<const clang::FieldDecl*> fields;  // index = field id
  const clang::FunctionDecl* program = nullptr;
  const Directive* program_directive = nullptr;
  const clang::ParmVarDecl* state_parameter = nullptr;
  std::map<const clang::Stmt*, const Directive*> block_directives;
  std::map<const clang::FunctionDecl*, const Directive*> cached;  // canonical decls
  std::set<const clang::FunctionDecl*> pure;                      // canonical decls
  std::map<const clang::VarDecl*, int> frame_slots;  // program-function locals -> frame
  std::map<int, clang::SourceLocation> reduce_op_named;  // field -> the reduce() clause that chose its operation

  const clang::SourceManager& sources() const { return ast.getSourceManager(); }
  int fieldIndex(const clang::FieldDecl* field) const;
  int fieldIndex(llvm::StringRef name) const;
  std::string sourceText(clang::SourceRange range) const;
  TextRange textRange(clang::SourceRange range) const;
  /// The text of `statement` with every program-function local replaced by its Frame
  /// member (`frame.x`): the form in which the master evaluates expressions.
  std::string frameText(const clang::Stmt* statement) const;
  /// Whether `statement` names the program function's parameter, and any of its locals.
  struct Names {
    bool state = false;
    bool locals = false;
  };
  Names namesIn(const clang::Stmt* statement) const;
  /// Visible and pure by the rules of the pragma language: system headers, builtins,
  /// `#pragma mssp pure`, [[gnu::pure]] and [[gnu::const]].
  bool isPureFunction(const clang::FunctionDecl* function) const;
  bool inUserCode(clang::SourceLocation where) const;
};

/// Finds the state struct, the program function, cached and pure functions and the
/// statement each block directive annotates; reports every directive that attaches to
/// nothing or to the wrong kind of declaration or statement.
bool attachDirectives(ProgramContext& context, const std::vector<Directive>& directives);

/// Classifies the state's fields (shape, speculable, reducible, scratch) and rejects pointers,
/// references, types the runtime cannot move and scratch() names that are no vector field.
bool analyzeState(ProgramContext& context);

/// Walks the program function: its locals become the Frame, its control flow the master's
/// state machine, its annotated statements the blocks (analyzed by analyzeBlock).
bool lowerProgram(ProgramContext& context);

/// Reads, writes, reductions and locals of one block; rejects writes to locals, writes of
/// a parallel_for that are neither partitioned nor reduced, and recursion.
bool analyzeBlock(ProgramContext& context, const clang::Stmt* statement, BlockModel& block);

/// Refuses the hidden state blocks reach: writes of globals, function-local statics, writes
/// through pointers kept in globals, and the library functions with hidden state
/// (HiddenStateFunctions.h). Runs once lowerProgram has analysed every block.
bool rejectHiddenState(ProgramContext& context);

/// `for (T i = A; i < B; ++i)` (or `i <= B`, `i++`, `i += 1`): a parallel_for's loop.
struct CountedLoop {
  const clang::VarDecl* variable = nullptr;
  const clang::Expr* first = nullptr;  // A
  const clang::Expr* bound = nullptr;  // B
  bool inclusive = false;              // i <= B
};
bool matchCountedLoop(const clang::ForStmt* loop, CountedLoop& out);

/// `std::swap(s.a, s.b);` or `s.a.swap(s.b);` of two distinct vector fields of one type (both
/// scratch or neither), named on the state parameter: a swap the runtime does by renaming.
std::optional<FieldSwap> matchFieldSwap(const ProgramContext& context, const clang::Stmt* statement);

/// The state fields an expression of the program body reads (all of them if it passes
/// the state itself somewhere).
std::vector<int> fieldsReadBy(const ProgramContext& context, const clang::Stmt* expression);

/// The edits of the annotated file that master and slave apply to their copies of it.
void planSourceEdits(ProgramContext& context, const std::vector<Directive>& directives);

}  // namespace msspc
