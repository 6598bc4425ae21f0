// The one list of library functions with hidden state. A block runs on whichever slave the
// runtime picks, possibly twice (after a squash), so anything a call keeps or reads besides
// its arguments makes the cluster run differ from the sequential one.
//
// Left out on purpose: rand_r, erand48, nrand48, jrand48 and the *_r forms (the caller
// passes the state); std::chrono::steady_clock::now (a monotonic clock, only meaningful as
// a difference: it times blocks, radiosity's among them, and cannot date anything).
#include "HiddenStateFunctions.h"

#include "clang/AST/ASTContext.h"
#include "clang/AST/DeclTemplate.h"
#include "clang/Basic/SourceManager.h"
#include "llvm/Support/ErrorHandling.h"

#include <algorithm>
#include <iterator>

namespace msspc {
namespace {

constexpr HiddenStateFunction kHiddenStateFunctions[] = {
    // One generator per process: each slave draws its own sequence, a squashed instance
    // draws again.
    {"rand", HiddenStateKind::RandomGenerator},
    {"srand", HiddenStateKind::RandomGenerator},
    {"random", HiddenStateKind::RandomGenerator},
    {"srandom", HiddenStateKind::RandomGenerator},
    {"initstate", HiddenStateKind::RandomGenerator},
    {"setstate", HiddenStateKind::RandomGenerator},
    {"drand48", HiddenStateKind::RandomGenerator},
    {"lrand48", HiddenStateKind::RandomGenerator},
    {"mrand48", HiddenStateKind::RandomGenerator},
    {"srand48", HiddenStateKind::RandomGenerator},
    {"seed48", HiddenStateKind::RandomGenerator},
    {"lcong48", HiddenStateKind::RandomGenerator},
    {"arc4random", HiddenStateKind::RandomGenerator},
    {"arc4random_uniform", HiddenStateKind::RandomGenerator},
    {"getrandom", HiddenStateKind::RandomGenerator},
    {"getentropy", HiddenStateKind::RandomGenerator},
    // The date or the process's CPU time: different on every node and in every run.
    {"time", HiddenStateKind::Clock},
    {"clock", HiddenStateKind::Clock},
    {"gettimeofday", HiddenStateKind::Clock},
    {"clock_gettime", HiddenStateKind::Clock},
    {"timespec_get", HiddenStateKind::Clock},
    {"ftime", HiddenStateKind::Clock},
    {"std::chrono::system_clock::now", HiddenStateKind::Clock},
    {"std::chrono::high_resolution_clock::now", HiddenStateKind::Clock},
    {"std::chrono::file_clock::now", HiddenStateKind::Clock},
    {"std::chrono::utc_clock::now", HiddenStateKind::Clock},
    {"std::chrono::tai_clock::now", HiddenStateKind::Clock},
    {"std::chrono::gps_clock::now", HiddenStateKind::Clock},
    // A position or a result buffer kept in the library between calls.
    {"strtok", HiddenStateKind::CallPosition},
    {"gmtime", HiddenStateKind::CallPosition},
    {"localtime", HiddenStateKind::CallPosition},
    {"asctime", HiddenStateKind::CallPosition},
    {"ctime", HiddenStateKind::CallPosition},
    {"tmpnam", HiddenStateKind::CallPosition},
    {"mblen", HiddenStateKind::CallPosition},
    {"mbtowc", HiddenStateKind::CallPosition},
    {"wctomb", HiddenStateKind::CallPosition},
    // Settings of the process: set on one node, they are not set on the others.
    {"setlocale", HiddenStateKind::ProcessSetting},
    {"localeconv", HiddenStateKind::ProcessSetting},
    {"uselocale", HiddenStateKind::ProcessSetting},
    {"std::locale::global", HiddenStateKind::ProcessSetting},
    {"getenv", HiddenStateKind::ProcessSetting},
    {"secure_getenv", HiddenStateKind::ProcessSetting},
    {"setenv", HiddenStateKind::ProcessSetting},
    {"putenv", HiddenStateKind::ProcessSetting},
    {"unsetenv", HiddenStateKind::ProcessSetting},
    {"tzset", HiddenStateKind::ProcessSetting},
    {"mktime", HiddenStateKind::ProcessSetting},
    {"getpid", HiddenStateKind::ProcessSetting},
};

constexpr const char* kRandomEngineTemplates[] = {
    "std::linear_congruential_engine", "std::mersenne_twister_engine", "std::subtract_with_carry_engine",
    "std::discard_block_engine",       "std::independent_bits_engine", "std::shuffle_order_engine",
};

bool inSystemHeader(const clang::Decl* decl) {
  const clang::SourceManager& sources = decl->getASTContext().getSourceManager();
  return sources.isInSystemHeader(sources.getExpansionLoc(decl->getLocation()));
}

}  // namespace

std::string nameWithoutInlineNamespaces(const clang::NamedDecl* decl) {
  std::string name = decl->getNameAsString();
  for (const clang::DeclContext* scope = decl->getDeclContext(); scope; scope = scope->getParent()) {
    if (auto* space = llvm::dyn_cast<clang::NamespaceDecl>(scope)) {
      if (space->isInline() || space->isAnonymousNamespace()) continue;
      name = space->getNameAsString() + "::" + name;
    } else if (auto* record = llvm::dyn_cast<clang::RecordDecl>(scope)) {
      name = record->getNameAsString() + "::" + name;
    }
  }
  return name;
}

const HiddenStateFunction* findHiddenStateFunction(const clang::FunctionDecl* function) {
  // A function of the user's own code with one of these names is the user's, and is followed.
  if (!function || !function->getIdentifier() || !inSystemHeader(function)) return nullptr;
  std::string name = nameWithoutInlineNamespaces(function);
  for (const HiddenStateFunction& entry : kHiddenStateFunctions)
    if (name == entry.name) return &entry;
  return nullptr;
}

bool isNondeterministicGeneratorType(const clang::CXXRecordDecl* record) {
  return record && inSystemHeader(record) && nameWithoutInlineNamespaces(record) == "std::random_device";
}

bool isRandomEngineType(const clang::CXXRecordDecl* record) {
  auto* specialization = llvm::dyn_cast_or_null<clang::ClassTemplateSpecializationDecl>(record);
  if (!specialization || !inSystemHeader(specialization)) return false;
  std::string name = nameWithoutInlineNamespaces(specialization->getSpecializedTemplate());
  return std::find(std::begin(kRandomEngineTemplates), std::end(kRandomEngineTemplates), name) !=
         std::end(kRandomEngineTemplates);
}

std::string hiddenStateReason(HiddenStateKind kind) {
  switch (kind) {
    case HiddenStateKind::RandomGenerator:
      return "keeps one generator per process: each slave draws its own sequence, and an instance run "
             "again after a squash draws new numbers";
    case HiddenStateKind::Clock:
      return "reads the date or the CPU time: both differ on every node and in every run";
    case HiddenStateKind::CallPosition:
      return "keeps a position or a result buffer between calls, in whichever process made the last call";
    case HiddenStateKind::ProcessSetting:
      return "reads or changes a setting of the process, one that every node holds for itself";
  }
  llvm_unreachable("a kind of hidden state without a reason");
}

std::string hiddenStateFix(HiddenStateKind kind) {
  switch (kind) {
    case HiddenStateKind::RandomGenerator:
      return "use a counter-based generator keyed by the iteration, e.g. Random123 (Philox) with a seed "
             "from the state and the loop index as the counter: every node then draws what the "
             "sequential run draws";
    case HiddenStateKind::Clock:
      return "put the time in the state before the program function if the results need it; to time "
             "a block, use std::chrono::steady_clock and only differences of its readings";
    case HiddenStateKind::CallPosition:
      return "use the form that takes the position or buffer as an argument (strtok_r, gmtime_r, "
             "localtime_r, asctime_r, ctime_r), with a local of the block";
    case HiddenStateKind::ProcessSetting:
      return "read or make the setting before the program function and put what the blocks need in the "
             "state";
  }
  llvm_unreachable("a kind of hidden state without a fix");
}

}  // namespace msspc
