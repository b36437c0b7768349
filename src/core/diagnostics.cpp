#include "core/diagnostics.hpp"

#include <fmt/format.h>

namespace seastrip {

void Diagnostics::add(Severity s, const SourceLoc& at, std::string message, std::string card,
                      int underline) {
  if (s == Severity::error) ++n_errors_;
  if (s == Severity::warning) ++n_warnings_;
  items_.push_back(Diagnostic{s, at, std::move(message), std::move(card), underline});
}

void Diagnostics::error(const SourceLoc& at, std::string message, std::string card, int underline) {
  add(Severity::error, at, std::move(message), std::move(card), underline);
}
void Diagnostics::warning(const SourceLoc& at, std::string message, std::string card,
                          int underline) {
  add(Severity::warning, at, std::move(message), std::move(card), underline);
}
void Diagnostics::note(const SourceLoc& at, std::string message, std::string card, int underline) {
  add(Severity::note, at, std::move(message), std::move(card), underline);
}

std::string render(const Diagnostic& d) {
  const char* kind = d.severity == Severity::error     ? "error"
                     : d.severity == Severity::warning ? "warning"
                                                       : "note";
  std::string out;
  if (d.where.known()) {
    out = fmt::format("{}:{}:{}: {}: {}\n", d.where.file, d.where.line,
                      d.where.column > 0 ? d.where.column : 1, kind, d.message);
  } else if (!d.where.file.empty()) {
    out = fmt::format("{}: {}: {}\n", d.where.file, kind, d.message);
  } else {
    out = fmt::format("seastrip: {}: {}\n", kind, d.message);
  }
  if (!d.card_text.empty() && d.where.known()) {
    out += fmt::format("{:>5} | {}\n", d.where.line, d.card_text);
    if (d.underline > 0 && d.where.column > 0) {
      std::string mark(static_cast<std::size_t>(d.where.column - 1), ' ');
      mark += '^';
      mark += std::string(static_cast<std::size_t>(d.underline - 1), '~');
      out += fmt::format("      | {}\n", mark);
    }
  }
  return out;
}

std::string Diagnostics::render(int cap) const {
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
    out += seastrip::render(d);
  }
  if (hidden > 0) out += fmt::format("seastrip: ... and {} more errors\n", hidden);
  return out;
}

}  // namespace seastrip
