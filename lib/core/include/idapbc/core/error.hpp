// Errors and diagnostics shared by every stage.
//
// Public: SourceLocation, UserError (the spec is wrong: a stable id, a
// location, a message), InternalError (a bug in idapbc), Warning and
// Diagnostics (a sink the library writes warnings to; it never prints),
// and the exit codes, mapped once in the CLI.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace idapbc {

// A position in a spec file: 1-based line and column, plus the path of the
// offending element inside the document ("/design/J_d/2/0").
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string path;
};

// The user's input is wrong. format() gives the one-line diagnostic
// "FILE:LINE:COL: error[ID]: message (at /path); hint".
class UserError : public std::runtime_error {
 public:
  UserError(std::string id, SourceLocation where, std::string message, std::string hint = {});
  const std::string& id() const { return id_; }
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  const std::string& hint() const { return hint_; }
  std::string format() const;

 private:
  std::string id_;
  SourceLocation where_;
  std::string message_;
  std::string hint_;
};

// A bug in idapbc: carries the C++ file and line; never shown for bad input.
class InternalError : public std::logic_error {
 public:
  InternalError(const std::string& what, const char* file, int line);
};

#define IDAPBC_CHECK(cond, what)                                   \
  do {                                                             \
    if (!(cond)) throw ::idapbc::InternalError(what, __FILE__, __LINE__); \
  } while (0)

struct Warning {
  std::string id;
  SourceLocation where;
  std::string message;
  std::string format() const;  // "FILE:LINE:COL: warning[ID]: message"
};

// Where the library puts warnings; the caller decides what to print.
struct Diagnostics {
  std::vector<Warning> warnings;
  void warn(std::string id, SourceLocation where, std::string message) {
    warnings.push_back({std::move(id), std::move(where), std::move(message)});
  }
};

// Process exit status, listed in the README.
enum class ExitCode : int {
  ok = 0,           // solved / derived
  not_solved = 1,   // partial, incompatible, unsolved
  bad_input = 2,    // bad spec or usage
  timeout = 3,      // --timeout reached
  internal = 4,     // a bug in idapbc
};

}  // namespace idapbc
