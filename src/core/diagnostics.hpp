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

struct Diagnostic {
  Severity severity = Severity::error;
  SourceLoc where;
  std::string message;
  std::string card_text;  ///< the source line, shown under the message when known
  int underline = 0;      ///< length of the ^~~ marker under the offending token (0: none)
};

class Diagnostics {
 public:
  void error(const SourceLoc& at, std::string message, std::string card = {}, int underline = 0);
  void warning(const SourceLoc& at, std::string message, std::string card = {}, int underline = 0);
  void note(const SourceLoc& at, std::string message, std::string card = {}, int underline = 0);
  /// A warning that has no place in the deck (e.g. found during the calculation).
  void warning(std::string message) { warning(SourceLoc{}, std::move(message)); }

  [[nodiscard]] int n_errors() const { return n_errors_; }
  [[nodiscard]] int n_warnings() const { return n_warnings_; }
  [[nodiscard]] const std::vector<Diagnostic>& all() const { return items_; }

  /// Render every diagnostic, compiler style, at most `cap` errors (then "... and N more").
  [[nodiscard]] std::string render(int cap = 50) const;

 private:
  void add(Severity s, const SourceLoc& at, std::string message, std::string card, int underline);
  std::vector<Diagnostic> items_;
  int n_errors_ = 0;
  int n_warnings_ = 0;
};

std::string render(const Diagnostic& d);

}  // namespace seastrip
