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

/// @brief Bad input: usage, configuration, map or key material (exit code 2). Every other Error
/// is a runtime fault (exit code 1).
class InputError : public Error {
 public:
  using Error::Error;
};

/// @brief A bad configuration key, type or value (exit code 2).
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

/// @brief A map file that is missing, of the wrong kind or too small (exit code 2).
class MapError : public InputError {
 public:
  using InputError::InputError;
};

/// @brief Bad command-line usage (exit code 2).
class UsageError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace escort
