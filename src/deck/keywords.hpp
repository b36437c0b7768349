// deck/keywords.hpp — the one table of deck keywords. Parsing, validation messages, the echo
// and manual/deck_reference.md (`seastrip --deck-reference`) are all generated from it.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace seastrip::deck {

struct Card;
struct ParseContext;

struct KeywordSpec {
  std::string_view name;          ///< upper case
  std::string_view syntax;        ///< e.g. "LPP <L>"
  std::string_view units;         ///< units of the values
  std::string_view default_text;  ///< "required", a default value, or "-"
  std::string_view chapter;       ///< report chapter the card serves
  std::string_view doc;           ///< one paragraph
  bool repeatable = false;        ///< may appear more than once
  void (*handler)(const Card&, ParseContext&) = nullptr;  ///< nullptr: reserved, not yet supported
};

std::span<const KeywordSpec> keyword_table();
const KeywordSpec* find_keyword(std::string_view upper_name);

/// The nearest keyword name (edit distance), or empty if none is close.
std::string suggest_keyword(std::string_view upper_name);

/// The deck reference in Markdown, generated from the table.
std::string deck_reference_markdown();

}  // namespace seastrip::deck
