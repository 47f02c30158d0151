// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Errors shared by every seabem module.
///  - InputError: bad user data (a file, a deck, a command-line value). Carries the location
///    (file, line, column; 0 = unknown) and a message saying what was expected and what was found.
///  - Error: a broken invariant of user data found later (SEABEM_REQUIRE), or a numerical failure.
/// SEABEM_ASSERT is for internal invariants and compiles away in Release builds.
#include <cassert>
#include <stdexcept>
#include <string>

namespace seabem {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  InputError(std::string file, int line, int column, const std::string& message)
      : Error(format(file, line, column, message)),
        file_(std::move(file)),
        line_(line),
        column_(column),
        message_(message) {}
  InputError(std::string file, const std::string& message) : InputError(std::move(file), 0, 0, message) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  static std::string format(const std::string& file, int line, int column, const std::string& message) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    if (line > 0 && column > 0) s += ":" + std::to_string(column);
    return s.empty() ? message : s + ": " + message;
  }
  std::string file_;
  int line_ = 0;
  int column_ = 0;
  std::string message_;
};

}  // namespace seabem

#define SEABEM_REQUIRE(cond, msg)                                        \
  do {                                                                   \
    if (!(cond)) throw ::seabem::Error(std::string("seabem: ") + (msg)); \
  } while (0)

#define SEABEM_ASSERT(cond) assert(cond)
