#include "core/diagnostics.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace seastrip {

void Diagnostics::add(Severity s, const SourceLoc& at, std::string message, std::string card, int underline) {
  if (s == Severity::error) ++n_errors_;
  if (s == Severity::warning) ++n_warnings_;
  Diagnostic d;
  d.severity = s;
  d.where = at;
  d.message = std::move(message);
  d.card_text = std::move(card);
  d.underline = underline;
  items_.push_back(std::move(d));
}

void Diagnostics::error(const SourceLoc& at, std::string message, std::string card, int underline) {
  add(Severity::error, at, std::move(message), std::move(card), underline);
}
void Diagnostics::warning(const SourceLoc& at, std::string message, std::string card, int underline) {
  add(Severity::warning, at, std::move(message), std::move(card), underline);
}
void Diagnostics::note(const SourceLoc& at, std::string message, std::string card, int underline) {
  add(Severity::note, at, std::move(message), std::move(card), underline);
}

namespace {
/// A byte shown as itself: printable ASCII, tab, or part of a UTF-8 sequence (>= 0x80).
bool shown_as_is(unsigned char u) { return u == '\t' || (u >= 0x20 && u != 0x7F); }

/// `text` with every control byte (NUL, ESC, CR, ...) written \xNN, so that a damaged file cannot
/// cut the messages short (fputs stops at a NUL) nor drive the terminal (guards issue 27 item 4).
std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (shown_as_is(u)) out += c;
    else out += fmt::format("\\x{:02X}", u);
  }
  return out;
}

/// The column of byte `column` (1-based) of `text` once escaped by printable().
int printable_column(const std::string& text, int column) {
  int shown = column;
  for (std::size_t i = 0; i + 1 < static_cast<std::size_t>(column) && i < text.size(); ++i)
    if (!shown_as_is(static_cast<unsigned char>(text[i]))) shown += 3;
  return shown;
}

std::string summary(const Diagnostic& d) {
  const std::string u = d.unit.empty() ? "" : " " + d.unit;
  return fmt::format("{}: {} times, {} = {:.6g} ... {:.6g}{}; worst {} {:.3g} at {} = {:.6g}{}: {}", d.kind, d.count,
                     d.over, d.lo, d.hi, u, d.measure, d.worst, d.over, d.worst_at, u, d.worst_message);
}

}  // namespace

void Diagnostics::repeated_warning(const SourceLoc& at, std::string message, const Repeat& r) {
  for (const std::size_t i : repeated_) {
    Diagnostic& d = items_[i];
    if (d.kind != r.kind) continue;
    ++d.count;
    d.lo = std::min(d.lo, r.at);
    d.hi = std::max(d.hi, r.at);
    if (r.value > d.worst) {
      d.worst = r.value;
      d.worst_at = r.at;
      d.worst_message = std::move(message);
    }
    d.message = summary(d);
    return;
  }
  add(Severity::warning, at, message, {}, 0);
  Diagnostic& d = items_.back();
  d.kind = r.kind;
  d.over = r.over;
  d.unit = r.unit;
  d.measure = r.measure;
  d.lo = d.hi = d.worst_at = r.at;
  d.worst = r.value;
  d.worst_message = std::move(message);
  repeated_.push_back(items_.size() - 1);
}

std::string render(const Diagnostic& d, const std::string& program) {
  const char* kind = d.severity == Severity::error ? "error" : d.severity == Severity::warning ? "warning" : "note";
  std::string out;
  if (d.where.known()) {
    out = fmt::format("{}:{}:{}: {}: {}\n", d.where.file, d.where.line, d.where.column > 0 ? d.where.column : 1, kind,
                      printable(d.message));
  } else if (!d.where.file.empty()) {
    out = fmt::format("{}: {}: {}\n", d.where.file, kind, printable(d.message));
  } else {
    out = fmt::format("{}: {}: {}\n", program, kind, printable(d.message));
  }
  if (!d.card_text.empty() && d.where.known()) {
    out += fmt::format("{:>5} | {}\n", d.where.line, printable(d.card_text));
    if (d.underline > 0 && d.where.column > 0) {
      const int from = printable_column(d.card_text, d.where.column);
      const int width = std::max(1, printable_column(d.card_text, d.where.column + d.underline) - from);
      std::string mark(static_cast<std::size_t>(from - 1), ' ');
      mark += '^';
      mark += std::string(static_cast<std::size_t>(width - 1), '~');
      out += fmt::format("      | {}\n", mark);
    }
  }
  return out;
}

std::string Diagnostics::render(int cap, const std::string& program) const {
  std::string out;
  int shown_errors = 0;
  int hidden = 0;
  for (const auto& d : items_) {
    if (d.severity == Severity::error) {
      if (shown_errors >= cap) {
        ++hidden;
        continue;
      }
      ++shown_errors;
    }
    out += seastrip::render(d, program);
  }
  if (hidden > 0) out += fmt::format("{}: ... and {} more errors\n", program, hidden);
  return out;
}

}  // namespace seastrip
