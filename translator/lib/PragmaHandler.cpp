// `#pragma mssp`: lexes the directive line, checks it against the grammar of the pragma
// language (translator/README.md) and records where the statement it annotates begins.
#include "Directive.h"
#include "Reporter.h"

#include "clang/Lex/LexDiagnostic.h"
#include "clang/Lex/Lexer.h"
#include "clang/Lex/Preprocessor.h"
#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringSwitch.h"
#include "llvm/Support/ErrorHandling.h"
#include "mssp/vocabulary.h"

#include <limits>
#include <optional>
#include <set>
#include <vector>

namespace msspc {

const char* directiveSpelling(Directive::Kind kind) {
  switch (kind) {
    case Directive::State: return "state";
    case Directive::Program: return "program";
    case Directive::Block: return "block";
    case Directive::ParallelFor: return "parallel_for";
    case Directive::SequentialFor: return "sequential_for";
    case Directive::Cached: return "cached";
    case Directive::Pure: return "pure";
  }
  llvm_unreachable("a directive kind without a spelling");
}

namespace {

constexpr const char* kDirectives[] = {"state", "program", "block", "parallel_for", "sequential_for", "cached", "pure"};
constexpr const char* kClauses[] = {"chunk", "reduce", "speculate", "scratch"};
// The predictors' spellings, as the vocabulary libmssp shares defines them.
const std::vector<const char*>& predictorSpellings() {
  static const std::vector<const char*> spellings = [] {
    std::vector<const char*> all;
    for (const auto& word : mssp::kPredictorWords) all.push_back(word.spelling);
    return all;
  }();
  return spellings;
}

/// The candidate `word` is most plausibly a misspelling of (letters left out, doubled,
/// swapped or replaced, capitals aside: at most a third of the candidate's letters), or "".
std::string closestSpelling(llvm::StringRef word, llvm::ArrayRef<const char*> candidates) {
  const std::string lower = word.lower();
  std::string best;
  unsigned best_distance = std::numeric_limits<unsigned>::max();
  for (llvm::StringRef candidate : candidates) {
    const unsigned allowed = std::max<unsigned>(1, (candidate.size() + 2) / 3);
    const unsigned distance = llvm::StringRef(lower).edit_distance(candidate, /*AllowReplacements=*/true, allowed);
    if (distance <= allowed && distance < best_distance) {
      best = candidate.str();
      best_distance = distance;
    }
  }
  return best;
}

/// "; did you mean 'X'?" when `word` looks like a misspelling of X, else "".
std::string didYouMean(llvm::StringRef word, llvm::ArrayRef<const char*> candidates) {
  const std::string closest = closestSpelling(word, candidates);
  return closest.empty() ? std::string() : " (did you mean '" + closest + "'?)";
}

/// A recursive-descent reader over the tokens of one directive line.
class DirectiveParser {
 public:
  DirectiveParser(std::vector<clang::Token> tokens, clang::SourceLocation end,
                  const clang::Preprocessor& pp, Reporter& reporter)
      : tokens_(std::move(tokens)), end_(end), pp_(pp), reporter_(reporter) {}

  bool parse(Directive& out) {
    if (atEnd()) {
      reporter_.error(end_, "empty mssp directive; write one of: state, program, block, "
                            "parallel_for, sequential_for, cached, pure");
      return false;
    }
    out.loc = here();
    std::string word = spelling();
    if (!isIdentifier()) return unknownDirective(word, out.loc);
    advance();
    std::optional<Directive::Kind> kind = llvm::StringSwitch<std::optional<Directive::Kind>>(word)
                                              .Case("state", Directive::State)
                                              .Case("program", Directive::Program)
                                              .Case("block", Directive::Block)
                                              .Case("parallel_for", Directive::ParallelFor)
                                              .Case("sequential_for", Directive::SequentialFor)
                                              .Case("cached", Directive::Cached)
                                              .Case("pure", Directive::Pure)
                                              .Default(std::nullopt);
    if (!kind) return unknownDirective(word, out.loc);
    out.kind = *kind;

    bool named = out.kind == Directive::Block || out.kind == Directive::ParallelFor ||
                 out.kind == Directive::SequentialFor;
    if (named) {
      if (atEnd() || !isIdentifier()) {
        reporter_.error(atEnd() ? end_ : here(),
                        std::string("'") + word + "' needs a name: write '#pragma mssp " +
                            word + " NAME'");
        return false;
      }
      // The name becomes an enumerator and a function name in the generated code.
      if (current().getIdentifierInfo()->isKeyword(pp_.getLangOpts())) {
        reporter_.error(here(), "'" + spelling() + "' is a C++ keyword and cannot name a " + word +
                                    ": the name becomes an identifier in the generated code; choose another");
        return false;
      }
      out.name = {spelling(), here()};
      advance();
    }
    if (out.kind == Directive::Cached) {
      if (!expectPunct(clang::tok::l_paren, "'(' after 'cached'; write cached(FIELD, ...)"))
        return false;
      if (!parseNameList(out.cached_fields, "a state field name")) return false;
    }
    return parseClauses(out, word);
  }

 private:
  bool parseClauses(Directive& out, const std::string& directive) {
    std::set<std::string> seen;
    while (!atEnd()) {
      std::string clause = spelling();
      clang::SourceLocation clause_loc = here();
      if (!isIdentifier() || (clause != "chunk" && clause != "reduce" && clause != "speculate" &&
                              clause != "scratch")) {
        reporter_.error(clause_loc, "unknown clause '" + clause + "' on '" + directive + "'" +
                                        didYouMean(clause, kClauses) + "; " + allowedClauses(out.kind));
        return false;
      }
      if (!clauseAllowed(out.kind, clause)) {
        reporter_.error(clause_loc, "clause '" + clause + "' is not allowed on '" + directive +
                                        "'; " + allowedClauses(out.kind) +
                                        (clause == "scratch" ? "; scratch(FIELD, ...) is a clause of "
                                                               "'#pragma mssp program'"
                                                             : ""));
        return false;
      }
      if (!seen.insert(clause).second && clause != "reduce") {  // reduce(+: a) reduce(max: b)
        reporter_.error(clause_loc, "clause '" + clause + "' appears twice; merge its lists");
        return false;
      }
      advance();
      if (!expectPunct(clang::tok::l_paren, "'(' after '" + clause + "'")) return false;
      bool ok = clause == "chunk"     ? parseChunk(out)
                : clause == "reduce"  ? parseReduce(out)
                : clause == "scratch" ? parseNameList(out.scratch, "a state field name")
                                      : parseSpeculate(out);
      if (!ok) return false;
    }
    return true;
  }

  static bool clauseAllowed(Directive::Kind kind, const std::string& clause) {
    if (clause == "speculate") return kind == Directive::Block || kind == Directive::ParallelFor;
    if (clause == "scratch") return kind == Directive::Program;
    return kind == Directive::ParallelFor;  // chunk, reduce
  }

  static std::string allowedClauses(Directive::Kind kind) {
    switch (kind) {
      case Directive::Block: return "a block takes only speculate(FIELD: PREDICTOR, ...)";
      case Directive::ParallelFor:
        return "a parallel_for takes chunk(N), reduce(+|max|min: FIELD, ...) and "
               "speculate(FIELD: PREDICTOR, ...)";
      case Directive::Program: return "a program takes only scratch(FIELD, ...)";
      default:
        return std::string("'") + directiveSpelling(kind) + "' takes no clauses";
    }
  }

  bool parseChunk(Directive& out) {
    if (atEnd() || current().isNot(clang::tok::numeric_constant)) {
      reporter_.error(atEnd() ? end_ : here(), "chunk() needs a positive integer literal, "
                                               "the number of iterations per block instance");
      return false;
    }
    clang::SourceLocation loc = here();
    std::string digits = spelling();
    if (digits.size() > 1 && digits[0] == '0') {
      reporter_.error(loc, "chunk(" + digits + "): C++ reads a number with a leading 0 as octal; write the "
                           "number of iterations in decimal, without it");
      return false;
    }
    int64_t value = 0;
    bool digits_only = !digits.empty();
    for (std::size_t i = 0; i < digits.size(); ++i) {
      if (digits[i] == '\'' && i > 0 && i + 1 < digits.size()) continue;  // C++14's 1'000 (the lexer checked it)
      int64_t digit = digits[i] - '0';
      if (digit < 0 || digit > 9 || value > (std::numeric_limits<int64_t>::max() - digit) / 10) {
        digits_only = false;
        break;
      }
      value = value * 10 + digit;
    }
    if (!digits_only || value == 0) {
      reporter_.error(loc, "chunk(" + digits + ") is not a positive decimal integer; write "
                           "the number of iterations per block instance, e.g. chunk(64)");
      return false;
    }
    out.chunk = value;
    advance();
    return expectPunct(clang::tok::r_paren, "')' after the chunk size");
  }

  bool parseReduce(Directive& out) {
    std::optional<ReduceOp> op;
    if (!atEnd() && (current().is(clang::tok::plus) || isIdentifier())) op = mssp::fromSpelling<ReduceOp>(spelling());
    if (!op) {
      reporter_.error(atEnd() ? end_ : here(),
                      "reduce() takes '+', 'max' or 'min': write reduce(+: FIELD, ...), reduce(max: FIELD, ...) "
                      "or reduce(min: FIELD, ...)");
      return false;
    }
    const std::string spelled = mssp::spelling(*op);
    advance();
    if (!expectPunct(clang::tok::colon, "':' after 'reduce(" + spelled + "'; write reduce(" + spelled + ": FIELD, ...)"))
      return false;
    std::vector<NameRef> names;
    if (!parseNameList(names, "a state field name")) return false;
    for (const NameRef& name : names) {
      for (const ReduceName& earlier : out.reduce)
        if (earlier.name == name.name) {
          reporter_.error(name.loc, "field '" + name.name + "' is named twice in reduce(); a field is reduced one way");
          return false;
        }
      out.reduce.push_back({name, *op});
    }
    return true;
  }

  bool parseSpeculate(Directive& out) {
    for (;;) {
      if (atEnd() || !isIdentifier()) {
        reporter_.error(atEnd() ? end_ : here(),
                        "speculate() expects FIELD: PREDICTOR, e.g. speculate(residual: last)");
        return false;
      }
      SpeculateClause clause;
      clause.field = {spelling(), here()};
      advance();
      if (!expectPunct(clang::tok::colon, "':' after the field name; write FIELD: PREDICTOR"))
        return false;
      if (atEnd() || !isIdentifier()) {
        reporter_.error(atEnd() ? end_ : here(), "expected a predictor: last, stride, fcm or dfcm");
        return false;
      }
      std::string predictor = spelling();
      if (std::optional<Predictor> known = mssp::fromSpelling<Predictor>(predictor)) {
        clause.predictor = *known;
      } else {
        reporter_.error(here(), "unknown predictor '" + predictor + "'" + didYouMean(predictor, predictorSpellings()) +
                                    "; the predictors are last, stride, fcm and dfcm");
        return false;
      }
      advance();
      out.speculate.push_back(clause);
      if (!atEnd() && current().is(clang::tok::comma)) { advance(); continue; }
      return expectPunct(clang::tok::r_paren, "')' or ',' in speculate()");
    }
  }

  bool parseNameList(std::vector<NameRef>& names, const char* what) {
    for (;;) {
      if (atEnd() || !isIdentifier()) {
        reporter_.error(atEnd() ? end_ : here(), std::string("expected ") + what);
        return false;
      }
      names.push_back({spelling(), here()});
      advance();
      if (!atEnd() && current().is(clang::tok::comma)) { advance(); continue; }
      return expectPunct(clang::tok::r_paren, "')' or ',' after the field name");
    }
  }

  bool unknownDirective(const std::string& word, clang::SourceLocation where) {
    reporter_.error(where, "unknown mssp directive '" + word + "'" + didYouMean(word, kDirectives) +
                               "; the directives are state, program, block, parallel_for, "
                               "sequential_for, cached and pure");
    return false;
  }

  bool expectPunct(clang::tok::TokenKind kind, const std::string& what) {
    if (atEnd() || current().isNot(kind)) {
      reporter_.error(atEnd() ? end_ : here(), "expected " + what);
      return false;
    }
    advance();
    return true;
  }

  bool atEnd() const { return position_ >= tokens_.size(); }
  const clang::Token& current() const { return tokens_[position_]; }
  void advance() { ++position_; }
  clang::SourceLocation here() const { return current().getLocation(); }
  bool isIdentifier() const { return current().getIdentifierInfo() != nullptr; }
  std::string spelling() const { return pp_.getSpelling(current()); }

  std::vector<clang::Token> tokens_;
  clang::SourceLocation end_;
  size_t position_ = 0;
  const clang::Preprocessor& pp_;
  Reporter& reporter_;
};

class MsspPragmaHandler : public clang::PragmaHandler {
 public:
  MsspPragmaHandler(std::vector<Directive>& directives, Reporter& reporter)
      : clang::PragmaHandler("mssp"), directives_(directives), reporter_(reporter) {}

  void HandlePragma(clang::Preprocessor& pp, clang::PragmaIntroducer introducer,
                    clang::Token& mssp_token) override {
    std::vector<clang::Token> tokens;
    clang::Token token;
    pp.LexUnexpandedToken(token);
    while (token.isNot(clang::tok::eod)) {
      tokens.push_back(token);
      pp.LexUnexpandedToken(token);
    }
    clang::SourceLocation last = tokens.empty() ? mssp_token.getLocation()
                                                : tokens.back().getLocation();
    DirectiveParser parser(std::move(tokens), token.getLocation(), pp, reporter_);
    Directive directive;
    if (!parser.parse(directive)) return;
    directive.hash = introducer.Loc;
    const clang::SourceManager& sources = pp.getSourceManager();
    if (auto next = clang::Lexer::findNextToken(sources.getExpansionLoc(last), sources,
                                                pp.getLangOpts()))
      if (next->isNot(clang::tok::eof)) directive.target = next->getLocation();
    directives_.push_back(std::move(directive));
  }

 private:
  std::vector<Directive>& directives_;
  Reporter& reporter_;
};

// Every pragma no other handler takes. `#pragma msp`, `#pragma MSSP` and the like are named:
// clang ignores an unknown pragma (with -Wunknown-pragmas, among many), and the block it was
// meant to mark would silently become part of another. The others get clang's own warning.
class UnknownPragmaHandler : public clang::PragmaHandler {
 public:
  explicit UnknownPragmaHandler(Reporter& reporter) : clang::PragmaHandler(llvm::StringRef()), reporter_(reporter) {}

  void HandlePragma(clang::Preprocessor& pp, clang::PragmaIntroducer, clang::Token& name) override {
    const clang::IdentifierInfo* identifier = name.getIdentifierInfo();
    static constexpr const char* kMssp[] = {"mssp"};
    if (identifier && !closestSpelling(identifier->getName(), kMssp).empty())
      reporter_.warning(name.getLocation(), "'#pragma " + identifier->getName().str() +
                                                "' is not an msspc directive, and is ignored; did you mean "
                                                "'#pragma mssp'?");
    else
      pp.Diag(name, clang::diag::warn_pragma_ignored);
    // The preprocessor discards the rest of the line itself, as for clang's EmptyPragmaHandler;
    // discarding here ran past the end of a `#pragma` with no name (found by fuzz_pragma).
  }

 private:
  Reporter& reporter_;
};

}  // namespace

void installPragmaHandler(clang::Preprocessor& preprocessor,
                          std::vector<Directive>& directives, Reporter& reporter) {
  preprocessor.AddPragmaHandler(new MsspPragmaHandler(directives, reporter));
  preprocessor.AddPragmaHandler(new UnknownPragmaHandler(reporter));
}

}  // namespace msspc
