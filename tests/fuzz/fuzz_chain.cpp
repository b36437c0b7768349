// libFuzzer target: the whole chain (deck -> ch.2 ... ch.11 -> the rendered outputs) on small fuzzed
// decks (guards issue 22, "Fuzzing and threads"). A deck that reads without errors must either run
// to the end or stop with a clean, reported failure (seastrip::Error: a deck error, exit 4, or a
// named numerical failure, exit 5); anything else, an uncaught std::exception (the program's exit 70),
// a crash, a sanitizer report, or "nan"/"inf" in a CSV file, is a finding. Decks beyond a few
// stations, frequencies, headings and speeds (fewer still with close-fit sections, and at most 32
// close-fit panels) are skipped so that one input runs in milliseconds (the size of a case changes
// the cost, not which code runs). Seeded from decks/ and
// tests/bad_decks/ (tests/fuzz/README.md says how to run it). A finding becomes a bad deck in
// tests/bad_decks/ or a behaviour test.
#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "deck/parse.hpp"
#include "pipeline.hpp"
#include "report/report.hpp"

namespace {

bool small_enough(const seastrip::deck::Deck& d) {
  if (d.stations.size() > 25 || d.points.size() > 4 || d.spectra.size() > 3 || d.mass_distribution.size() > 25)
    return false;
  for (const auto& s : d.stations)
    if (s.points.size() > 40) return false;
  const std::size_t n_freq = d.frequencies.value.size(), n_head = d.headings_deg.value.size(),
                    n_speed = d.speeds.value.size();
  if (n_freq > 8 || n_head > 4 || n_speed > 3) return false;
  // at most 16 frequency-heading-speed combinations (an input must run well inside libFuzzer's 10 s
  // under the sanitizers, some 40 times slower than Release), 8 with close-fit sections (one solve
  // per section and encounter frequency)
  const std::size_t combos = n_freq * std::max<std::size_t>(n_head, 1) * std::max<std::size_t>(n_speed, 1);
  const bool close_fit = d.section_method.value == seastrip::deck::SectionMethod::close_fit;
  if (combos > (close_fit ? 8u : 16u)) return false;
  // close-fit at most 32 panels: the default 64 (CLOSE_FIT_PANELS) costs about 4 times as much per
  // solve, and the seed small_close_fit.dat took more than 10 s under the sanitizers with it
  if (close_fit && d.close_fit_panels.value > 32) return false;
  return true;
}

/// A whole alphabetic token "nan" or "inf" (any case) in a CSV file: a non-finite number was printed.
bool has_non_finite(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    if (!std::isalpha(static_cast<unsigned char>(s[i]))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    std::string w;
    while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j])))
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(s[j++])));
    if (w == "nan" || w == "inf" || w == "infinity") return true;
    i = j;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 20000) return 0;  // a small deck
  const std::string text(reinterpret_cast<const char*>(data), size);
  seastrip::Diagnostics diag;
  try {
    const auto deck = seastrip::deck::read_deck_from_text("fuzz.dat", text, diag);
    if (diag.n_errors() != 0 || !small_enough(deck)) return 0;
    const seastrip::Results results = seastrip::run_case(deck, diag);
    seastrip::report::ReportOptions options;
    options.reproducible = true;
    options.deck_name = "fuzz";
    for (const auto& f : seastrip::report::render_outputs(results, deck, diag, options)) {
      if (f.name.size() > 4 && f.name.compare(f.name.size() - 4, 4, ".csv") == 0 && has_non_finite(f.content)) {
        std::fprintf(stderr, "fuzz_chain: a non-finite number in %s\n", f.name.c_str());
        std::abort();
      }
    }
  } catch (const seastrip::Error&) {
    // a clean, reported failure (exit 2-5) is fine
  }
  return 0;
}
