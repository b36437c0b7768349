// core/diagnostics.hpp — compiler-style diagnostics (file:line:col: error: ...), collected in a sink
// so that one run reports every problem of a deck at once.
#pragma once

#include <string>
#include <vector>

namespace seastrip {

/// A place in an input file. line and column are 1-based; 0 means "unknown".
struct SourceLoc {
  std::string file;  ///< path as given on the command line (or include card)
  int line = 0;
  int column = 0;
  [[nodiscard]] bool known() const { return line > 0; }
};

enum class Severity { note, warning, error };

/// What varies between repeats of one kind of warning (issue 18 item 7). Warnings of the same
/// severity and `kind` are aggregated into one line that gives how often it occurred, the range of
/// the parameter it occurred over and the occurrence with the worst (largest) `measure`.
struct Repeat {
  std::string kind;     ///< the message without its varying numbers; equal kinds are aggregated
  std::string over;     ///< the varying parameter, e.g. "omega"
  std::string unit;     ///< its unit, e.g. "rad/s" (may be empty)
  double at = 0.0;      ///< its value at this occurrence
  std::string measure;  ///< what makes an occurrence worse, e.g. "energy-balance error"
  double value = 0.0;   ///< its value at this occurrence (larger is worse)
};

struct Diagnostic {
  Severity severity = Severity::error;
  SourceLoc where;
  std::string message;    ///< for an aggregated warning: the one line that summarises every occurrence
  std::string card_text;  ///< the source line, shown under the message when known
  int underline = 0;      ///< length of the ^~~ marker under the offending token (0: none)
  // aggregation (see Repeat): how many occurrences, their range and the worst one
  int count = 1;
  std::string kind, over, unit, measure;
  double lo = 0.0, hi = 0.0;           ///< range of Repeat::at
  double worst_at = 0.0, worst = 0.0;  ///< Repeat::at and Repeat::value of the worst occurrence
  std::string worst_message;           ///< the full message of the worst occurrence
};

class Diagnostics {
 public:
  void error(const SourceLoc& at, std::string message, std::string card = {}, int underline = 0);
  void warning(const SourceLoc& at, std::string message, std::string card = {}, int underline = 0);
  void note(const SourceLoc& at, std::string message, std::string card = {}, int underline = 0);
  /// A warning that has no place in the deck (e.g. found during the calculation).
  void warning(std::string message) { warning(SourceLoc{}, std::move(message)); }
  /// A warning that may occur many times (per frequency, per section, ...): every occurrence with
  /// the same `r.kind` is aggregated into one line, "<kind>: <n> times, <over> = <lo> ... <hi>
  /// <unit>; worst <measure> <value> at <over> = <at> <unit>: <full message of the worst>". The
  /// location is that of the first occurrence. A single occurrence prints its message unchanged.
  void repeated_warning(const SourceLoc& at, std::string message, const Repeat& r);

  [[nodiscard]] int n_errors() const { return n_errors_; }
  [[nodiscard]] int n_warnings() const { return n_warnings_; }
  [[nodiscard]] const std::vector<Diagnostic>& all() const { return items_; }

  /// Render every diagnostic, compiler style, at most `cap` errors (then "... and N more").
  /// Diagnostics without a place are prefixed "<program>: " (e.g. "seastrip section").
  [[nodiscard]] std::string render(int cap = 50, const std::string& program = "seastrip") const;

 private:
  void add(Severity s, const SourceLoc& at, std::string message, std::string card, int underline);
  std::vector<Diagnostic> items_;
  std::vector<std::size_t> repeated_;  ///< indices of the aggregated warnings in items_
  int n_errors_ = 0;
  int n_warnings_ = 0;
};

std::string render(const Diagnostic& d, const std::string& program = "seastrip");

}  // namespace seastrip
