// The C and C++ library functions and types that keep hidden state: a generator, a clock,
// a position between calls, a per-process setting. msspc assumes every other function of a
// system header is pure (it writes nothing but its result), so this list is the one place
// that says otherwise; a block that reaches one of these is refused (HiddenState.cpp).
#pragma once

#include "clang/AST/Decl.h"
#include "clang/AST/DeclCXX.h"

#include <string>

namespace msspc {

/// What a library function hides, which decides the fix msspc suggests.
enum class HiddenStateKind {
  RandomGenerator,  // rand, random, drand48, std::random_device: one sequence per process
  Clock,            // time, gettimeofday, system_clock::now: the date, different per node
  CallPosition,     // strtok, gmtime: a static position or buffer kept between calls
  ProcessSetting,   // setlocale, getenv: a setting each node holds for itself
};

struct HiddenStateFunction {
  const char* name;  // qualified, without inline namespaces: "rand", "std::chrono::system_clock::now"
  HiddenStateKind kind;
};

/// The entry for `function` when it is one of the listed library functions (declared in a
/// system header), nullptr otherwise.
const HiddenStateFunction* findHiddenStateFunction(const clang::FunctionDecl* function);

/// True for std::random_device (it reads the node's entropy source: hidden wherever it is).
bool isNondeterministicGeneratorType(const clang::CXXRecordDecl* record);

/// True for the std:: random engines (mersenne_twister_engine, ...; mt19937 and
/// default_random_engine are aliases of them): harmless as a block's local, hidden state
/// when global or static.
bool isRandomEngineType(const clang::CXXRecordDecl* record);

/// Why a call of this kind differs on the cluster, as the middle of a diagnostic.
std::string hiddenStateReason(HiddenStateKind kind);

/// The fix for a call or type of this kind, as the end of a diagnostic.
std::string hiddenStateFix(HiddenStateKind kind);

/// `decl`'s qualified name with inline namespaces left out (std::chrono::_V2::system_clock
/// is std::chrono::system_clock), as users write it and as the list spells it.
std::string nameWithoutInlineNamespaces(const clang::NamedDecl* decl);

}  // namespace msspc
