#pragma once
/// @file spy_filter.hpp
/// @brief The expression of `escort-spy echo --filter`, evaluated on a sample's JSON:
///   robot_id == 3 && behaviour == "MC"      pose.x >= 10.5 || !(tick < 100)
/// Grammar (hand-written recursive descent):
///   or := and ("||" and)*      and := cmp ("&&" cmp)*      cmp := unary (("=="|"!="|"<"|"<="|">"|">=") unary)?
///   unary := "!" unary | "(" or ")" | NUMBER | STRING | true | false | null | PATH
///   PATH := NAME ("." (NAME | DIGITS))*   (a JSON field; a digit segment indexes an array)
/// A missing field is null. Numbers compare as numbers and strings as strings; == across types is
/// false, an ordering across types is false. A value alone is true unless null, false, 0 or "".
#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace escort::tools::spy {

/// @brief A filter expression that does not parse: what was expected, and where.
class FilterError : public std::runtime_error {
 public:
  FilterError(const std::string& what, std::size_t position) : std::runtime_error(what), position_(position) {}
  /// @brief Offset of the offending character in the expression, 0-based.
  std::size_t position() const { return position_; }

 private:
  std::size_t position_;
};

/// @brief The value at the dotted @p path of @p j ("pose.x", "poses.0.robot_id"), or null. A key
/// that itself has dots ("weights.distance") is found too.
nlohmann::ordered_json lookupField(const nlohmann::ordered_json& j, const std::string& path);

/// @brief A parsed filter expression.
class Filter {
 public:
  struct Node;
  /// @brief Parses @p expression. @throws FilterError on a syntax error.
  static Filter parse(const std::string& expression);
  ~Filter();
  Filter(Filter&&) noexcept;
  Filter& operator=(Filter&&) noexcept;

  /// @brief True when @p sample satisfies the expression.
  bool matches(const nlohmann::ordered_json& sample) const;

 private:
  explicit Filter(std::unique_ptr<Node> root);
  std::unique_ptr<Node> root_;
};

}  // namespace escort::tools::spy
