#include "spy_term.hpp"

#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace escort::tools::spy {

bool stdoutIsTerminal() { return ::isatty(STDOUT_FILENO) == 1; }

bool terminalHasColour() {
  const char* term = std::getenv("TERM");
  return std::getenv("NO_COLOR") == nullptr && term && std::strcmp(term, "dumb") != 0;
}

void terminalSize(int& columns, int& rows) {
  winsize w{};
  if (::ioctl(STDOUT_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0 && w.ws_row > 0) {
    columns = w.ws_col;
    rows = w.ws_row;
  } else {
    columns = 80;
    rows = 24;
  }
}

void redrawInPlace(const std::string& text) {
  if (stdoutIsTerminal())
    std::cout << "\x1b[H\x1b[J" << text << std::flush;
  else
    std::cout << text << "\n" << std::flush;
}

RawTerminal::RawTerminal() {
  if (::isatty(STDIN_FILENO) == 1 && ::tcgetattr(STDIN_FILENO, &saved_) == 0) {
    termios raw = saved_;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    active_ = ::tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
  }
  std::cout << "\x1b[?1049h\x1b[?25l" << std::flush;  // alternate screen, cursor hidden
}

RawTerminal::~RawTerminal() {
  std::cout << "\x1b[0m\x1b[?25h\x1b[?1049l" << std::flush;
  if (active_) ::tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
}

int RawTerminal::key(int timeout_ms) {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0 || !(p.revents & POLLIN)) return -1;
  unsigned char c = 0;
  return ::read(STDIN_FILENO, &c, 1) == 1 ? c : -1;
}

}  // namespace escort::tools::spy
