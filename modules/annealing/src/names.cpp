// The command-line words of the annealing enums (see options.h and parallel.h).
#include <olsa/annealing/options.h>
#include <olsa/annealing/parallel.h>

#include <initializer_list>

namespace olsa::annealing {

namespace {
/// The value among `all` whose word is `word`.
template <class Enum>
std::optional<Enum> parseWord(std::string_view word, std::initializer_list<Enum> all) {
  for (const Enum value : all)
    if (word == toString(value)) return value;
  return std::nullopt;
}
}  // namespace

const char* toString(InitMode mode) {
  switch (mode) {
    case InitMode::Random: return "random";
    case InitMode::Greedy: return "greedy";
    case InitMode::GreedyMax: return "greedy_max";
  }
  return "?";
}

const char* toString(Quality quality) {
  switch (quality) {
    case Quality::Fast: return "fast";
    case Quality::Default: return "default";
    case Quality::Best: return "best";
  }
  return "?";
}

const char* toString(HeightMode mode) { return mode == HeightMode::Data ? "data" : "lsq"; }
const char* toString(ErrorNorm norm) { return norm == ErrorNorm::Max ? "max" : "rms"; }
const char* toString(DomainMode mode) {
  switch (mode) {
    case DomainMode::Hull: return "hull";
    case DomainMode::Data: return "data";
    case DomainMode::Automatic: return "auto";
  }
  return "unknown";
}
const char* toString(BudgetRule rule) { return rule == BudgetRule::Area ? "area" : "points"; }

std::optional<InitMode> parseInitMode(std::string_view word) {
  return parseWord(word, {InitMode::Random, InitMode::Greedy, InitMode::GreedyMax});
}
std::optional<Quality> parseQuality(std::string_view word) {
  return parseWord(word, {Quality::Fast, Quality::Default, Quality::Best});
}
std::optional<HeightMode> parseHeightMode(std::string_view word) {
  return parseWord(word, {HeightMode::LeastSquares, HeightMode::Data});
}
std::optional<DomainMode> parseDomainMode(std::string_view word) {
  return parseWord(word, {DomainMode::Hull, DomainMode::Data, DomainMode::Automatic});
}
std::optional<ErrorNorm> parseErrorNorm(std::string_view word) { return parseWord(word, {ErrorNorm::Rms, ErrorNorm::Max}); }
std::optional<BudgetRule> parseBudgetRule(std::string_view word) {
  return parseWord(word, {BudgetRule::Points, BudgetRule::Area});
}

}  // namespace olsa::annealing
