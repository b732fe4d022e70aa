#pragma once
/// @file spy_term.hpp
/// @brief escort-spy's terminal: tables refreshed in place (plain ANSI), and the raw keyboard mode
/// of `map` that is always undone (RAII, and on SIGINT/SIGTERM through the stop flag).
#include <termios.h>

#include <string>

namespace escort::tools::spy {

/// @brief True when standard output is a terminal (then tables refresh in place).
bool stdoutIsTerminal();
/// @brief True when the terminal shows colour ($TERM not "dumb", $NO_COLOR unset).
bool terminalHasColour();
/// @brief The terminal's size in characters (80 x 24 when unknown).
void terminalSize(int& columns, int& rows);

/// @brief Replaces what the previous call printed with @p text (cursor home, clear to the end) on a
/// terminal; elsewhere prints @p text followed by a blank line.
void redrawInPlace(const std::string& text);

/// @brief The alternate screen, hidden cursor and unbuffered, unechoed keys while it lives.
class RawTerminal {
 public:
  RawTerminal();
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;
  /// @brief The next key typed, or -1 after @p timeout_ms without one.
  int key(int timeout_ms);

 private:
  bool active_ = false;
  termios saved_{};
};

}  // namespace escort::tools::spy
