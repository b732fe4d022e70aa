#include "escort/core/fuzzy.hpp"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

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
}

FuzzyController::~FuzzyController() = default;
FuzzyController::FuzzyController(FuzzyController&&) noexcept = default;
FuzzyController& FuzzyController::operator=(FuzzyController&&) noexcept = default;

double FuzzyController::operator()(double a, double b) const {
  a_->setValue(std::clamp(a, -1.0, 1.0));
  b_->setValue(std::clamp(b, -1.0, 1.0));
  engine_->process();
  const double v = out_->getValue();
  return std::isfinite(v) ? v : 0.0;
}

}  // namespace escort
