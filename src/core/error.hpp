// core/error.hpp — the exception hierarchy and exit codes of seastrip.
//
// Three kinds of failure, three mechanisms (see manual/architecture.md):
//   bad command line -> UsageError (2); unreadable file -> IoError (3);
//   bad deck (syntax or meaning) -> DeckError (4) after all diagnostics are listed;
//   numerical failure -> CalcError (5), whose message names chapter, section, frequency,
//   heading and speed; our own bug -> SEASTRIP_ASSERT (abort).
#pragma once

#include <stdexcept>
#include <string>

namespace seastrip {

enum class ExitCode : int {
  success = 0,
  usage = 2,
  io = 3,
  deck = 4,
  calculation = 5,
  internal = 70,
};

class Error : public std::runtime_error {
 public:
  Error(const std::string& what, ExitCode code) : std::runtime_error(what), code_(code) {}
  [[nodiscard]] ExitCode exit_code() const { return code_; }

 private:
  ExitCode code_;
};

class UsageError : public Error {
 public:
  explicit UsageError(const std::string& what) : Error(what, ExitCode::usage) {}
};

class IoError : public Error {
 public:
  explicit IoError(const std::string& what) : Error(what, ExitCode::io) {}
};

class DeckError : public Error {
 public:
  explicit DeckError(const std::string& what) : Error(what, ExitCode::deck) {}
};

/// Where in the chain a numerical failure happened. Unused fields stay negative / empty.
struct CalcContext {
  std::string chapter;          ///< e.g. "ch.3 (2-D potential coefficients)"
  int section = -1;             ///< station index, 1-based as printed, or -1
  double omega = -1.0;          ///< wave or oscillation frequency [rad/s], or < 0
  double heading_deg = -999.0;  ///< wave heading [deg], or -999
  double speed_ms = -1.0;       ///< ship speed [m/s], or < 0
};

std::string describe(const CalcContext& where);

class CalcError : public Error {
 public:
  CalcError(const CalcContext& where, const std::string& what)
      : Error(describe(where) + ": " + what, ExitCode::calculation), where_(where), detail_(what) {}
  [[nodiscard]] const CalcContext& where() const { return where_; }
  /// The message without the context prefix (to re-throw with more context).
  [[nodiscard]] const std::string& detail() const { return detail_; }

 private:
  CalcContext where_;
  std::string detail_;
};

[[noreturn]] void assertion_failed(const char* expr, const char* msg, const char* file, int line);

}  // namespace seastrip

#define SEASTRIP_ASSERT(cond, msg) \
  ((cond) ? static_cast<void>(0) : ::seastrip::assertion_failed(#cond, msg, __FILE__, __LINE__))
