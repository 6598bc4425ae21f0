// What every analysis stage needs: places relative to the source root, source text,
// expressions rewritten over the master's Frame, and the purity rule for calls.
#include "Analysis.h"
#include "HiddenStateFunctions.h"

#include "clang/AST/RecursiveASTVisitor.h"
#include "clang/Lex/Lexer.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/Path.h"

#include <algorithm>

namespace msspc {

namespace {
std::string absolutePath(llvm::StringRef path) {
  llvm::SmallString<256> absolute(path);
  llvm::sys::fs::make_absolute(absolute);
  llvm::sys::path::remove_dots(absolute, /*remove_dot_dot=*/true);
  return std::string(absolute.str());
}
}  // namespace

PlaceMapper::PlaceMapper(const clang::SourceManager& sources, std::string root)
    : sources_(sources), root_(absolutePath(root)) {}

std::string PlaceMapper::relativePath(llvm::StringRef path) const {
  std::string absolute = absolutePath(path);
  if (absolute.size() > root_.size() && absolute.compare(0, root_.size(), root_) == 0 &&
      absolute[root_.size()] == '/')
    return absolute.substr(root_.size() + 1);
  return absolute;
}

SourcePlace PlaceMapper::place(clang::SourceLocation where) const {
  clang::PresumedLoc presumed = sources_.getPresumedLoc(sources_.getExpansionLoc(where));
  if (presumed.isInvalid()) return {};
  return {relativePath(presumed.getFilename()), presumed.getLine(), presumed.getColumn()};
}

int ProgramContext::fieldIndex(const clang::FieldDecl* field) const {
  auto it = std::find(fields.begin(), fields.end(), field);
  return it == fields.end() ? -1 : static_cast<int>(it - fields.begin());
}

int ProgramContext::fieldIndex(llvm::StringRef name) const {
  for (size_t i = 0; i < fields.size(); ++i)
    if (fields[i]->getName() == name) return static_cast<int>(i);
  return -1;
}

TextRange ProgramContext::textRange(clang::SourceRange range) const {
  clang::CharSourceRange chars = clang::Lexer::makeFileCharRange(
      clang::CharSourceRange::getTokenRange(range), sources(), ast.getLangOpts());
  if (chars.isInvalid()) return {};
  unsigned begin = sources().getFileOffset(chars.getBegin());
  unsigned end = sources().getFileOffset(chars.getEnd());
  return {begin, end - begin, true};
}

std::string ProgramContext::sourceText(clang::SourceRange range) const {
  clang::CharSourceRange chars = clang::Lexer::makeFileCharRange(
      clang::CharSourceRange::getTokenRange(range), sources(), ast.getLangOpts());
  return std::string(clang::Lexer::getSourceText(chars, sources(), ast.getLangOpts()));
}

namespace {
/// The places in an expression where a program-function local is named.
class LocalReferences : public clang::RecursiveASTVisitor<LocalReferences> {
 public:
  explicit LocalReferences(const ProgramContext& context) : context_(context) {}
  bool VisitDeclRefExpr(clang::DeclRefExpr* reference) {
    auto* variable = llvm::dyn_cast<clang::VarDecl>(reference->getDecl());
    auto slot = variable ? context_.frame_slots.find(variable) : context_.frame_slots.end();
    if (slot != context_.frame_slots.end())
      found.push_back({context_.sources().getExpansionLoc(reference->getLocation()), slot->second});
    if (reference->getDecl() == context_.state_parameter) names_state = true;
    return true;
  }
  struct Reference {
    clang::SourceLocation where;
    int slot;
  };
  std::vector<Reference> found;
  bool names_state = false;

 private:
  const ProgramContext& context_;
};
}  // namespace

ProgramContext::Names ProgramContext::namesIn(const clang::Stmt* statement) const {
  LocalReferences references(*this);
  references.TraverseStmt(const_cast<clang::Stmt*>(statement));
  return {references.names_state, !references.found.empty()};
}

std::string ProgramContext::frameText(const clang::Stmt* statement) const {
  TextRange range = textRange(statement->getSourceRange());
  if (!range.valid) return sourceText(statement->getSourceRange());
  LocalReferences references(*this);
  references.TraverseStmt(const_cast<clang::Stmt*>(statement));
  std::sort(references.found.begin(), references.found.end(),
            [&](const auto& a, const auto& b) {
              return sources().getFileOffset(a.where) < sources().getFileOffset(b.where);
            });
  clang::FileID file = sources().getFileID(sources().getExpansionLoc(statement->getBeginLoc()));
  llvm::StringRef buffer = sources().getBufferData(file);
  std::string text;
  unsigned position = range.offset;
  for (const auto& reference : references.found) {
    unsigned offset = sources().getFileOffset(reference.where);
    if (offset < position || offset >= range.offset + range.length) continue;
    text += buffer.substr(position, offset - position).str();
    text += "mssp_frame." + model.frame[reference.slot].frame_name;
    position = offset + clang::Lexer::MeasureTokenLength(reference.where, sources(),
                                                         ast.getLangOpts());
  }
  text += buffer.substr(position, range.offset + range.length - position).str();
  return text;
}

bool ProgramContext::inUserCode(clang::SourceLocation where) const {
  return where.isValid() && !sources().isInSystemHeader(sources().getExpansionLoc(where));
}

bool ProgramContext::isPureFunction(const clang::FunctionDecl* function) const {
  if (findHiddenStateFunction(function)) return false;  // rand, time, ...: system, yet not pure
  if (function->getBuiltinID() != 0) return true;
  if (!inUserCode(function->getLocation())) return true;
  if (pure.count(function->getCanonicalDecl())) return true;
  for (const clang::FunctionDecl* declaration : function->redecls())
    if (declaration->hasAttr<clang::PureAttr>() || declaration->hasAttr<clang::ConstAttr>())
      return true;
  return false;
}

namespace {
class FieldReads : public clang::RecursiveASTVisitor<FieldReads> {
 public:
  explicit FieldReads(const ProgramContext& context) : context_(context) {}
  bool VisitMemberExpr(clang::MemberExpr* member) {
    auto* base = llvm::dyn_cast<clang::DeclRefExpr>(member->getBase()->IgnoreParenImpCasts());
    if (!base || base->getDecl() != context_.state_parameter) return true;
    int field = context_.fieldIndex(llvm::dyn_cast<clang::FieldDecl>(member->getMemberDecl()));
    if (field >= 0) {
      fields.insert(field);
      ++through_members;
    }
    return true;
  }
  bool VisitDeclRefExpr(clang::DeclRefExpr* reference) {
    if (reference->getDecl() == context_.state_parameter) ++references;
    return true;
  }
  std::set<int> fields;
  int references = 0;
  int through_members = 0;

 private:
  const ProgramContext& context_;
};
}  // namespace

std::vector<int> fieldsReadBy(const ProgramContext& context, const clang::Stmt* expression) {
  FieldReads reads(context);
  reads.TraverseStmt(const_cast<clang::Stmt*>(expression));
  std::vector<int> fields;
  if (reads.references > reads.through_members) {
    for (size_t i = 0; i < context.fields.size(); ++i) fields.push_back(static_cast<int>(i));
    return fields;
  }
  return {reads.fields.begin(), reads.fields.end()};
}

}  // namespace msspc
