// main.cpp — the command line only: arguments -> read deck -> run_case -> report -> exit code.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/section_tool.hpp"
#include "core/error.hpp"
#include "deck/keywords.hpp"
#include "deck/parse.hpp"
#include "pipeline.hpp"
#include "report/report.hpp"

namespace {

using namespace seastrip;
namespace fs = std::filesystem;

const char* usage_text =
    "usage: seastrip DECK [--out DIR] [--check] [--reproducible] [--quiet]\n"
    "       seastrip section --breadth B --draught T --area-coefficient S --omega LIST [options]\n"
    "       seastrip --deck-reference | --version | --help\n"
    "\n"
    "Ship motions in waves by ordinary strip theory, after J.M.J. Journee's SEAWAY (report 815, 1988).\n"
    "\n"
    "  DECK              card deck to run (see manual/deck_reference.md)\n"
    "  --out DIR         output folder (default: a folder named after the deck, in the current directory)\n"
    "  --check           read and check the deck only; compute nothing, write nothing\n"
    "  --reproducible    omit version and date from the report banner (for golden outputs)\n"
    "  --quiet           print errors only\n"
    "  section ...       2-D coefficients of one Lewis section as CSV (seastrip section --help)\n"
    "  --deck-reference  print the deck keyword reference (Markdown)\n"
    "\n"
    "Exit codes: 0 success, 2 bad command line, 3 file cannot be read or written, 4 errors in the deck,\n"
    "5 numerical failure.\n";

struct Args {
  std::string deck;
  std::string out;
  bool check = false;
  bool reproducible = false;
  bool quiet = false;
};

Args parse_args(const std::vector<std::string>& a) {
  Args args;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& w = a[i];
    if (w == "--out" || w == "-o") {
      if (i + 1 >= a.size()) throw UsageError("--out expects a folder name");
      args.out = a[++i];
    } else if (w == "--check") {
      args.check = true;
    } else if (w == "--reproducible") {
      args.reproducible = true;
    } else if (w == "--quiet" || w == "-q") {
      args.quiet = true;
    } else if (!w.empty() && w[0] == '-') {
      throw UsageError(fmt::format("unknown option \"{}\" (see seastrip --help)", w));
    } else if (args.deck.empty()) {
      args.deck = w;
    } else {
      throw UsageError(fmt::format("only one deck may be given; got \"{}\" and \"{}\"", args.deck, w));
    }
  }
  if (args.deck.empty()) throw UsageError("no deck given (see seastrip --help)");
  return args;
}

void print_summary(const Diagnostics& diag, const char* what) {
  std::fprintf(stderr, "seastrip: %d error%s, %d warning%s; %s\n", diag.n_errors(), diag.n_errors() == 1 ? "" : "s",
               diag.n_warnings(), diag.n_warnings() == 1 ? "" : "s", what);
}

int run(const std::vector<std::string>& a) {
  if (!a.empty() && a[0] == "section") {
    return cli::run_section_tool(std::vector<std::string>(a.begin() + 1, a.end()), std::cout, std::cerr);
  }
  if (!a.empty() && (a[0] == "--help" || a[0] == "-h")) {
    std::fputs(usage_text, stdout);
    return 0;
  }
  if (!a.empty() && a[0] == "--version") {
    std::printf("seastrip %s\n", SEASTRIP_VERSION);
    return 0;
  }
  if (!a.empty() && a[0] == "--deck-reference") {
    std::fputs(deck::deck_reference_markdown().c_str(), stdout);
    return 0;
  }
  const Args args = parse_args(a);

  Diagnostics diag;
  const deck::Deck deck = deck::read_deck(args.deck, diag);
  if (diag.n_errors() > 0) {
    std::fputs(diag.render().c_str(), stderr);
    print_summary(diag, "no calculation was run (exit code 4)");
    return static_cast<int>(ExitCode::deck);
  }
  const std::string stem = fs::path(args.deck).stem().string();
  if (args.check) {
    // Building the ship also checks hydrostatic sanity (GM, LCG, mass); it is cheap.
    const auto ship = ch02::build_ship(deck, diag);
    if (!args.quiet) std::fputs(diag.render().c_str(), stderr);
    if (!args.quiet) std::printf("seastrip: %s: deck is valid (%zu stations)\n", args.deck.c_str(), ship.n_sections());
    return 0;
  }
  const fs::path out_dir = args.out.empty() ? fs::path(stem) : fs::path(args.out);
  report::prepare_output_dir(out_dir);  // fail before computing

  const Results results = run_case(deck, diag);
  report::ReportOptions options;
  options.reproducible = args.reproducible;
  options.deck_name = stem;
  const auto files = report::render_outputs(results, deck, diag, options);
  report::write_atomically(out_dir, files);
  if (!args.quiet) {
    std::fputs(diag.render().c_str(), stderr);
    std::printf("seastrip: report written to %s\n", (out_dir / (stem + ".out")).string().c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  try {
    return run(a);
  } catch (const seastrip::UsageError& e) {
    std::fprintf(stderr, "seastrip: error: %s\n", e.what());
    return static_cast<int>(e.exit_code());
  } catch (const seastrip::Error& e) {
    std::fprintf(stderr, "seastrip: error: %s\n", e.what());
    return static_cast<int>(e.exit_code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seastrip: internal error: %s\n", e.what());
    return static_cast<int>(seastrip::ExitCode::internal);
  } catch (...) {
    std::fprintf(stderr, "seastrip: internal error: unknown exception\n");
    return static_cast<int>(seastrip::ExitCode::internal);
  }
}
