#pragma once
/// @file fuzzy.hpp
/// @brief A two-input, one-output Takagi-Sugeno controller (paper IV.B.2) loaded with fuzzylite
/// from an FLL rule-base file, so that a user can retune it without recompiling.
///
/// escort's rule bases live in config/fuzzy/ (written by scripts/make_rulebases.py, which
/// documents the tables): scout_speed.fll, scout_turn_cf.fll, scout_turn_mc.fll.
#include <memory>
#include <string>

namespace fl {
class Engine;
class InputVariable;
class OutputVariable;
}  // namespace fl

namespace escort {

/// @brief Directory of the rule bases: $ESCORT_FUZZY_DIR, else the installed config/fuzzy.
std::string fuzzyRuleDir();

/// @brief One Takagi-Sugeno engine with inputs and output in [-1, 1].
class FuzzyController {
 public:
  /// @brief Loads @p file (an FLL engine with exactly two inputs and one output).
  /// @throws ConfigError naming the file when it is missing or not a valid rule base.
  explicit FuzzyController(const std::string& file);
  ~FuzzyController();
  FuzzyController(FuzzyController&&) noexcept;
  FuzzyController& operator=(FuzzyController&&) noexcept;

  /// @brief Output for inputs @p a and @p b (each clamped to [-1, 1]); 0 when no rule fires.
  double operator()(double a, double b) const;

 private:
  std::unique_ptr<fl::Engine> engine_;
  fl::InputVariable* a_ = nullptr;
  fl::InputVariable* b_ = nullptr;
  fl::OutputVariable* out_ = nullptr;
};

}  // namespace escort
