#pragma once
/// @file fuzzy.hpp
/// @brief A two-input, one-output Takagi-Sugeno controller (paper IV.B.2) loaded with fuzzylite
/// from an FLL rule-base file, so that a user can retune it without recompiling.
///
/// fuzzylite parses and validates the rule base. A base of the usual Takagi-Sugeno shape (two
/// inputs of triangles, constant outputs, rules "if a is X and b is Y then out is Z [with w]",
/// AlgebraicProduct conjunction, weighted-average defuzzifier) is then evaluated by a flat loop over
/// its rules: the same arithmetic in the same order as fl::Engine::process(), which walks an
/// expression tree of virtual calls and costs about 25 000 instructions an evaluation. The flat
/// form is checked against the engine on a grid of inputs when loaded; any other rule base, or one
/// that fails the check, runs through the engine.
///
/// escort's rule bases live in config/fuzzy/ (written by scripts/make_rulebases.py, which
/// documents the tables): scout_speed.fll, scout_turn_cf.fll, scout_turn_mc.fll.
#include <memory>
#include <string>

namespace escort {

/// @brief Directory of the rule bases: $ESCORT_FUZZY_DIR, else dataDir()/fuzzy.
std::string fuzzyRuleDir();

/// @brief One Takagi-Sugeno engine with inputs and output in [-1, 1].
///
/// A rule base is parsed, checked and compiled once per process (controllers of the same file
/// share it); each controller that needs the engine itself works on its own copy.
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
  /// @brief The same through fl::Engine::process() (the reference of the flat evaluator).
  double viaEngine(double a, double b) const;
  /// @brief True when the flat evaluator is in use.
  bool flat() const;

  struct RuleBase;  // the parsed engine and its flat form (fuzzy.cpp)

 private:
  std::shared_ptr<const RuleBase> base_;
  struct Own;  // this controller's copy of the engine, made on first use
  mutable std::unique_ptr<Own> own_;
};

}  // namespace escort
