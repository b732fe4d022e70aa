#pragma once
/// @file error.hpp
/// @brief escort's one exception family: configuration and start-up errors only (STYLE.md 5).
/// Expected outcomes (a blocked plan, a lost convoy) are values, never exceptions.
#include <stdexcept>
#include <string>

namespace escort {

/// @brief Root of every escort exception; the message names the key, file or value at fault.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @brief A bad configuration key, type or value (exit code 2).
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// @brief A map file that is missing, of the wrong kind or too small (exit code 2).
class MapError : public Error {
 public:
  using Error::Error;
};

/// @brief Bad command-line usage (exit code 2).
class UsageError : public Error {
 public:
  using Error::Error;
};

}  // namespace escort
