#include "escort/core/fuzzy.hpp"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "escort/core/data_dir.hpp"
#include "escort/core/error.hpp"

namespace escort {

std::string fuzzyRuleDir() {
  if (const char* env = std::getenv("ESCORT_FUZZY_DIR"); env && *env) return env;
  return dataDir() + "/fuzzy";
}

namespace {

struct FlatRule {
  int a_term, b_term;  // index into the input's terms
  double weight, out;  // rule weight, constant output
};

double evaluateEngine(fl::Engine& e, double a, double b) {
  e.getInputVariable(0)->setValue(std::clamp(a, -1.0, 1.0));
  e.getInputVariable(1)->setValue(std::clamp(b, -1.0, 1.0));
  e.process();
  const double v = e.getOutputVariable(0)->getValue();
  return std::isfinite(v) ? v : 0.0;
}

}  // namespace

struct FuzzyController::RuleBase {
  std::unique_ptr<fl::Engine> engine;  // parsed and checked; only read after construction
  std::vector<const fl::Term*> a_terms, b_terms;
  std::vector<FlatRule> rules;  // empty: evaluate through the engine
  double out_default = 0;

  double flat(double a, double b) const {
    a = std::clamp(a, -1.0, 1.0), b = std::clamp(b, -1.0, 1.0);
    double mu_a[16], mu_b[16];  // compile() accepts at most 16 terms an input
    for (std::size_t i = 0; i < a_terms.size(); ++i) mu_a[i] = a_terms[i]->membership(a);
    for (std::size_t i = 0; i < b_terms.size(); ++i) mu_b[i] = b_terms[i]->membership(b);
    // General activation: every rule whose degree exceeds fuzzylite's tolerance, in order;
    // weighted average of the constant outputs (Takagi-Sugeno).
    double sum = 0, weights = 0;
    for (const auto& r : rules) {
      const double degree = r.weight * (mu_a[r.a_term] * mu_b[r.b_term]);
      if (!fl::Op::isGt(degree, 0.0)) continue;  // fuzzylite's test: a rule fires above its macheps
      sum += degree * r.out;
      weights += degree;
    }
    if (!(weights > 0)) return out_default;
    const double v = sum / weights;
    return std::isfinite(v) ? v : 0.0;
  }

  bool compile();
};

bool FuzzyController::RuleBase::compile() {
  // Only the shape escort's rule bases have; anything else stays with the engine.
  const fl::InputVariable *a = engine->getInputVariable(0), *b = engine->getInputVariable(1);
  const fl::OutputVariable* out = engine->getOutputVariable(0);
  if (engine->numberOfRuleBlocks() != 1) return false;
  const fl::RuleBlock* block = engine->getRuleBlock(0);
  if (!block->isEnabled() || !block->getConjunction() || block->getConjunction()->className() != "AlgebraicProduct")
    return false;
  if (!a->isEnabled() || !b->isEnabled() || !out->isEnabled()) return false;
  if (a->getMinimum() != -1 || a->getMaximum() != 1 || b->getMinimum() != -1 || b->getMaximum() != 1) return false;
  if (!out->getDefuzzifier() || out->getDefuzzifier()->className() != "WeightedAverage" || out->isLockValueInRange())
    return false;
  out_default = std::isfinite(out->getDefaultValue()) ? out->getDefaultValue() : 0.0;
  auto terms = [](const fl::Variable* v, std::vector<const fl::Term*>& into) {
    for (std::size_t i = 0; i < v->numberOfTerms(); ++i) {
      const fl::Term* t = v->getTerm(i);
      if (t->className() != "Triangle") return false;
      into.push_back(t);
    }
    return into.size() <= 16;
  };
  if (!terms(a, a_terms) || !terms(b, b_terms)) return false;
  auto index = [](const fl::Variable* v, const std::string& name) {
    for (std::size_t i = 0; i < v->numberOfTerms(); ++i)
      if (v->getTerm(i)->getName() == name) return static_cast<int>(i);
    return -1;
  };
  for (std::size_t r = 0; r < block->numberOfRules(); ++r) {
    const fl::Rule* rule = block->getRule(r);
    if (!rule->isEnabled()) continue;
    std::istringstream text(rule->getText());
    std::string w[12];
    int n = 0;
    while (n < 12 && text >> w[n]) ++n;
    // if A is X and B is Y then O is Z [with W]
    if (n != 12 || w[0] != "if" || w[1] != a->getName() || w[2] != "is" || w[4] != "and" || w[5] != b->getName() ||
        w[6] != "is" || w[8] != "then" || w[9] != out->getName() || w[10] != "is")
      return false;
    std::string rest;
    if (text >> rest) {
      std::string weight;
      if (rest != "with" || !(text >> weight) || (text >> rest)) return false;
    }
    const int ta = index(a, w[3]), tb = index(b, w[7]);
    const fl::Term* z = out->getTerm(w[11]);
    if (ta < 0 || tb < 0 || !z || z->className() != "Constant") return false;
    rules.push_back({ta, tb, rule->getWeight(), z->membership(0)});
  }
  if (rules.empty()) return false;
  // The flat form must give what the engine gives, to the bit (the same arithmetic).
  fl::Engine probe(*engine);
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      const double x = -1.1 + i * 0.22, y = -1.1 + j * 0.22;
      if (!(flat(x, y) == evaluateEngine(probe, x, y))) return false;
    }
  return true;
}

struct FuzzyController::Own {
  fl::Engine engine;
};

namespace {

std::shared_ptr<const FuzzyController::RuleBase> loadRuleBase(const std::string& file) {
  if (!std::filesystem::exists(file)) throw ConfigError(file + ": no such fuzzy rule base (set ESCORT_FUZZY_DIR)");
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // One parse per distinct rule base and process: the eight scouts of a mission share three.
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const FuzzyController::RuleBase>> cache;  // by content
  std::lock_guard lock(mutex);
  if (auto it = cache.find(text); it != cache.end()) return it->second;
  auto base = std::make_shared<FuzzyController::RuleBase>();
  try {
    base->engine.reset(fl::FllImporter().fromString(text));
  } catch (const fl::Exception& e) {
    throw ConfigError(file + ": not a valid FLL rule base: " + e.getWhat());
  }
  std::string status;
  if (!base->engine || base->engine->numberOfInputVariables() != 2 || base->engine->numberOfOutputVariables() != 1 ||
      !base->engine->isReady(&status))
    throw ConfigError(file + ": expected a ready engine with 2 inputs and 1 output " + status);
  if (!base->compile()) base->rules.clear(), base->a_terms.clear(), base->b_terms.clear();
  cache[text] = base;
  return base;
}

}  // namespace

FuzzyController::FuzzyController(const std::string& file) : base_(loadRuleBase(file)) {}

FuzzyController::~FuzzyController() = default;
FuzzyController::FuzzyController(FuzzyController&&) noexcept = default;
FuzzyController& FuzzyController::operator=(FuzzyController&&) noexcept = default;

bool FuzzyController::flat() const { return !base_->rules.empty(); }

double FuzzyController::operator()(double a, double b) const { return flat() ? base_->flat(a, b) : viaEngine(a, b); }

double FuzzyController::viaEngine(double a, double b) const {
  if (!own_) own_ = std::make_unique<Own>(Own{fl::Engine(*base_->engine)});
  return evaluateEngine(own_->engine, a, b);
}

}  // namespace escort
