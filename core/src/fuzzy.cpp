#include "escort/core/fuzzy.hpp"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "escort/core/error.hpp"

#ifndef ESCORT_FUZZY_DIR_DEFAULT
#define ESCORT_FUZZY_DIR_DEFAULT "config/fuzzy"
#endif

namespace escort {

std::string fuzzyRuleDir() {
  if (const char* env = std::getenv("ESCORT_FUZZY_DIR"); env && *env) return env;
  return ESCORT_FUZZY_DIR_DEFAULT;
}

FuzzyController::FuzzyController(const std::string& file) {
  if (!std::filesystem::exists(file)) throw ConfigError(file + ": no such fuzzy rule base (set ESCORT_FUZZY_DIR)");
  try {
    engine_.reset(fl::FllImporter().fromFile(file));
  } catch (const fl::Exception& e) {
    throw ConfigError(file + ": not a valid FLL rule base: " + e.getWhat());
  }
  std::string status;
  if (!engine_ || engine_->numberOfInputVariables() != 2 || engine_->numberOfOutputVariables() != 1 ||
      !engine_->isReady(&status))
    throw ConfigError(file + ": expected a ready engine with 2 inputs and 1 output " + status);
  a_ = engine_->getInputVariable(0);
  b_ = engine_->getInputVariable(1);
  out_ = engine_->getOutputVariable(0);
  if (!compile()) rules_.clear();
}

bool FuzzyController::compile() {
  // Only the shape escort's rule bases have; anything else stays with the engine.
  if (engine_->numberOfRuleBlocks() != 1) return false;
  const fl::RuleBlock* block = engine_->getRuleBlock(0);
  if (!block->isEnabled() || !block->getConjunction() || block->getConjunction()->className() != "AlgebraicProduct")
    return false;
  if (!a_->isEnabled() || !b_->isEnabled() || !out_->isEnabled()) return false;
  if (a_->getMinimum() != -1 || a_->getMaximum() != 1 || b_->getMinimum() != -1 || b_->getMaximum() != 1) return false;
  if (!out_->getDefuzzifier() || out_->getDefuzzifier()->className() != "WeightedAverage" || out_->isLockValueInRange())
    return false;
  out_default_ = std::isfinite(out_->getDefaultValue()) ? out_->getDefaultValue() : 0.0;
  auto terms = [](const fl::Variable* v, std::vector<const fl::Term*>& out) {
    for (std::size_t i = 0; i < v->numberOfTerms(); ++i) {
      const fl::Term* t = v->getTerm(i);
      if (t->className() != "Triangle") return false;
      out.push_back(t);
    }
    return true;
  };
  if (!terms(a_, a_terms_) || !terms(b_, b_terms_) || a_terms_.size() > 16 || b_terms_.size() > 16) return false;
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
    if (n != 12) return false;
    if (w[0] != "if" || w[1] != a_->getName() || w[2] != "is" || w[4] != "and" || w[5] != b_->getName() ||
        w[6] != "is" || w[8] != "then" || w[9] != out_->getName() || w[10] != "is")
      return false;
    std::string rest;
    if (text >> rest) {
      std::string weight;
      if (rest != "with" || !(text >> weight) || (text >> rest)) return false;
    }
    const int ta = index(a_, w[3]), tb = index(b_, w[7]);
    const fl::Term* z = out_->getTerm(w[11]);
    if (ta < 0 || tb < 0 || !z || z->className() != "Constant") return false;
    rules_.push_back({ta, tb, rule->getWeight(), z->membership(0)});
  }
  if (rules_.empty()) return false;
  // The flat form must give what the engine gives.
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) {
      const double a = -1 + i * 0.05, b = -1 + j * 0.05;
      const double flat = (*this)(a, b), ref = viaEngine(a, b);
      if (!(flat == ref)) return false;  // the same arithmetic: the same bits
    }
  return true;
}

FuzzyController::~FuzzyController() = default;
FuzzyController::FuzzyController(FuzzyController&&) noexcept = default;
FuzzyController& FuzzyController::operator=(FuzzyController&&) noexcept = default;

double FuzzyController::operator()(double a, double b) const {
  if (rules_.empty()) return viaEngine(a, b);
  a = std::clamp(a, -1.0, 1.0), b = std::clamp(b, -1.0, 1.0);
  double mu_a[16], mu_b[16];  // compile() accepts at most 16 terms an input
  for (std::size_t i = 0; i < a_terms_.size(); ++i) mu_a[i] = a_terms_[i]->membership(a);
  for (std::size_t i = 0; i < b_terms_.size(); ++i) mu_b[i] = b_terms_[i]->membership(b);
  // General activation: every rule whose degree exceeds fuzzylite's tolerance, in order; weighted average of the
  // constant outputs (Takagi-Sugeno).
  double sum = 0, weights = 0;
  for (const auto& r : rules_) {
    const double degree = r.weight * (mu_a[r.a_term] * mu_b[r.b_term]);
    if (!fl::Op::isGt(degree, 0.0)) continue;  // fuzzylite's test: a rule fires above its macheps
    sum += degree * r.out;
    weights += degree;
  }
  if (!(weights > 0)) return out_default_;
  const double v = sum / weights;
  return std::isfinite(v) ? v : 0.0;
}

double FuzzyController::viaEngine(double a, double b) const {
  a_->setValue(std::clamp(a, -1.0, 1.0));
  b_->setValue(std::clamp(b, -1.0, 1.0));
  engine_->process();
  const double v = out_->getValue();
  return std::isfinite(v) ? v : 0.0;
}

}  // namespace escort
