// The state struct: which types the runtime can move between nodes, and how (whole, by
// elements, by rows). Nodes share no memory, so pointers and references are rejected.
#include "Analysis.h"

#include "clang/AST/DeclTemplate.h"

namespace msspc {
namespace {

enum class Category { Invalid, Arithmetic, TriviallyCopyable, Elements, Rows, NestedWithVectors };

const clang::ClassTemplateSpecializationDecl* stdTemplate(clang::QualType type, llvm::StringRef name) {
  auto* specialization =
      llvm::dyn_cast_or_null<clang::ClassTemplateSpecializationDecl>(type->getAsCXXRecordDecl());
  if (!specialization || !specialization->isInStdNamespace() || specialization->getName() != name)
    return nullptr;
  return specialization;
}

class StateTypeChecker {
 public:
  explicit StateTypeChecker(ProgramContext& context) : context_(context) {}

  /// `where` and `path` name the state field being checked, for the diagnostic.
  Category check(clang::QualType type, clang::SourceLocation where, const std::string& path) {
    clang::QualType canonical = type.getCanonicalType();
    std::string spelled = type.getAsString(context_.ast.getPrintingPolicy());
    if (canonical->isPointerType() || canonical->isMemberPointerType()) {
      context_.reporter.error(where, "state field '" + path + "' is a pointer (" + spelled +
                                         "); nodes share no memory: store an index into a "
                                         "std::vector of the state instead");
      return Category::Invalid;
    }
    if (canonical->isReferenceType()) {
      context_.reporter.error(where, "state field '" + path + "' is a reference (" + spelled +
                                         "); nodes share no memory: store the value itself, or "
                                         "an index into a std::vector of the state");
      return Category::Invalid;
    }
    if (canonical->isArithmeticType() || canonical->isEnumeralType()) return Category::Arithmetic;
    if (auto* array = context_.ast.getAsConstantArrayType(canonical)) {
      Category element = check(array->getElementType(), where, path + "[]");
      return simpleOrInvalid(element, where, path, spelled);
    }
    if (auto* vector = stdTemplate(canonical, "vector")) {
      clang::QualType element_type = vector->getTemplateArgs()[0].getAsType();
      Category element = check(element_type, where, path + "[]");
      if (element == Category::Invalid) return Category::Invalid;
      if (element == Category::Elements || element == Category::Rows) return Category::Rows;
      return Category::Elements;
    }
    if (auto* array = stdTemplate(canonical, "array")) {
      Category element = check(array->getTemplateArgs()[0].getAsType(), where, path + "[]");
      return simpleOrInvalid(element, where, path, spelled);
    }
    const clang::CXXRecordDecl* record = canonical->getAsCXXRecordDecl();
    if (!record || record->isInStdNamespace() || !record->hasDefinition() || record->isUnion() ||
        record->getNumBases() != 0 || record->isPolymorphic()) {
      unsupported(where, path, spelled);
      return Category::Invalid;
    }
    bool holds_vectors = false;
    for (const clang::FieldDecl* member : record->fields()) {
      Category category = check(member->getType(), where, path + "." + member->getNameAsString());
      if (category == Category::Invalid) return Category::Invalid;
      if (category != Category::Arithmetic && category != Category::TriviallyCopyable)
        holds_vectors = true;
    }
    if (!holds_vectors) return Category::TriviallyCopyable;
    addCodec(record);
    return Category::NestedWithVectors;
  }

 private:
  Category simpleOrInvalid(Category element, clang::SourceLocation where, const std::string& path,
                           const std::string& spelled) {
    if (element == Category::Arithmetic || element == Category::TriviallyCopyable)
      return Category::TriviallyCopyable;
    if (element != Category::Invalid) unsupported(where, path, spelled);
    return Category::Invalid;
  }

  void unsupported(clang::SourceLocation where, const std::string& path, const std::string& spelled) {
    context_.reporter.error(
        where, "state field '" + path + "' has type " + spelled +
                   ", which the runtime cannot send between nodes; use arithmetic scalars, "
                   "std::array, std::vector of trivially copyable elements, std::vector of such "
                   "vectors, or structs of those");
  }

  void addCodec(const clang::CXXRecordDecl* record) {
    std::string name = record->getQualifiedNameAsString();
    for (const NestedCodec& codec : context_.model.state.codecs)
      if (codec.type == name) return;
    NestedCodec codec;
    codec.type = name;
    for (const clang::FieldDecl* member : record->fields()) codec.members.push_back(member->getNameAsString());
    context_.model.state.codecs.push_back(std::move(codec));
  }

  ProgramContext& context_;
};

bool isReducible(clang::QualType type, const clang::ASTContext& ast) {
  clang::QualType canonical = type.getCanonicalType();
  auto arithmetic = [](clang::QualType t) {
    return t->isArithmeticType() && !t->isEnumeralType() && !t->isBooleanType();
  };
  if (arithmetic(canonical)) return true;
  if (auto* array = ast.getAsConstantArrayType(canonical)) return arithmetic(array->getElementType());
  for (const char* name : {"vector", "array"})
    if (auto* container = stdTemplate(canonical, name))
      return arithmetic(container->getTemplateArgs()[0].getAsType().getCanonicalType());
  return false;
}

/// `#pragma mssp program scratch(f, ...)`: the fields whose rows stay on the slaves. Only a
/// std::vector can be left there row by row; a field that moves whole would have no home.
void markScratch(ProgramContext& context) {
  if (!context.program_directive) return;
  for (const NameRef& name : context.program_directive->scratch) {
    int field = context.fieldIndex(name.name);
    if (field < 0) {
      context.reporter.error(name.loc, "scratch() names '" + name.name + "', which is not a field of the state "
                                           "struct '" + context.model.state.type + "'; name a std::vector field "
                                           "of the state that the program's blocks write row by row");
      continue;
    }
    StateField& model = context.model.state.fields[field];
    if (model.shape == FieldShape::Whole) {
      context.reporter.error(name.loc, "scratch field '" + name.name + "' must be a std::vector whose elements "
                                           "or rows a parallel_for writes; it has type " + model.type +
                                           ", which moves as one value and so cannot stay spread over the "
                                           "slaves: remove it from scratch()");
      continue;
    }
    model.scratch = true;
  }
}

}  // namespace

bool analyzeState(ProgramContext& context) {
  StateModel& state = context.model.state;
  state.type = context.state->getQualifiedNameAsString();
  state.place = context.places.place(context.state->getLocation());
  if (context.state->getNumBases() != 0 || context.state->isPolymorphic()) {
    context.reporter.error(context.state->getLocation(),
                           "the state struct must be a plain struct without base classes or "
                           "virtual functions; make the bases members");
    return false;
  }
  StateTypeChecker checker(context);
  for (const clang::FieldDecl* field : context.state->fields()) {
    Category category = checker.check(field->getType(), field->getLocation(), field->getNameAsString());
    if (category == Category::Invalid) continue;
    StateField model;
    model.name = field->getNameAsString();
    model.type = field->getType().getAsString(context.ast.getPrintingPolicy());
    model.shape = category == Category::Elements ? FieldShape::Elements
                  : category == Category::Rows   ? FieldShape::Rows
                                                 : FieldShape::Whole;
    clang::QualType canonical = field->getType().getCanonicalType();
    model.arithmetic_scalar = canonical->isArithmeticType() && !canonical->isEnumeralType();
    model.reducible = isReducible(field->getType(), context.ast);
    context.fields.push_back(field);
    state.fields.push_back(std::move(model));
  }
  if (state.fields.empty() && !context.reporter.failed()) {
    context.reporter.error(context.state->getLocation(), "the state struct has no fields; "
                                                         "blocks share their data through it");
  }
  if (!context.reporter.failed()) markScratch(context);
  return !context.reporter.failed();
}

}  // namespace msspc
