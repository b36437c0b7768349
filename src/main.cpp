// main.cpp — the command line only: arguments -> read deck -> run_case -> report -> exit code.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/section_tool.hpp"
#include "cli/template.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "deck/keywords.hpp"
#include "deck/parse.hpp"
#include "pipeline.hpp"
#include "report/export_wamit.hpp"  // --export wamit
#include "report/plots.hpp"         // --plots
#include "report/report.hpp"
#include "report/run_folder.hpp"

namespace {

using namespace seastrip;
namespace fs = std::filesystem;

const char* usage_text =
    "usage: seastrip DECK... [--out DIR] [--check] [--reproducible] [--quiet] [--plots] [--export wamit]\n"
    "       seastrip batch LIST [--out DIR] [options]      (LIST: one deck path per line)\n"
    "       seastrip template [FILE]                       (a commented starter deck)\n"
    "       seastrip section --breadth B --draught T --area-coefficient S --omega LIST [options]\n"
    "       seastrip --deck-reference | --version | --help\n"
    "\n"
    "Ship motions in waves by ordinary strip theory, after J.M.J. Journee's SEAWAY (report 815, 1988).\n"
    "\n"
    "  DECK...           card deck(s) to run (see manual/deck_reference.md); several decks run one after\n"
    "                    the other, each into its own folder, with a summary of failures\n"
    "  --out DIR         output folder (default: a folder named after the deck, in the current directory);\n"
    "                    with several decks, DIR/<deck name> for each\n"
    "  --check           read and check the deck only; compute nothing, write nothing\n"
    "  --reproducible    omit version and date from the report banner (for golden outputs)\n"
    "  --quiet           print errors only\n"
    "  --threads N       worker threads (default: all cores); results are identical for any N\n"
    "  --timing          print the wall time of each chapter on stderr\n"
    "  --plots           also write figures (gnuplot data + scripts, PNG and SVG when gnuplot is on PATH)\n"
    "                    into DIR/plots/\n"
    "  --export wamit    also write the zero-speed results as WAMIT files <deck>.1 .3 .4 .hst (ULEN = 1 m)\n"
    "                    and rao_export.csv (see manual/outputs_and_exports.md)\n"
    "  section ...       2-D coefficients of one Lewis section as CSV (seastrip section --help)\n"
    "  --deck-reference  print the deck keyword reference (Markdown)\n"
    "\n"
    "Exit codes: 0 success, 2 bad command line, 3 file cannot be read or written, 4 errors in the deck,\n"
    "5 numerical failure; for several decks, the largest code of any deck.\n";

struct Args {
  std::vector<std::string> decks;
  std::string out;
  bool check = false;
  bool reproducible = false;
  bool quiet = false;
  bool plots = false;         ///< --plots
  std::string export_format;  ///< --export (only "wamit")
  int threads = 0;            ///< --threads; 0: all cores
  bool timing = false;        ///< --timing
};

Args parse_args(const std::vector<std::string>& a, bool require_deck = true) {
  Args args;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& w = a[i];
    if (w == "--out" || w == "-o") {
      if (i + 1 >= a.size()) throw UsageError("--out expects a folder name");
      // "--out --quiet" is a forgotten folder name, not a folder called --quiet (guards issue 27
      // item 5); a folder whose name begins with '-' is given as ./-name.
      if (a[i + 1].size() > 1 && a[i + 1][0] == '-')
        throw UsageError(fmt::format("--out expects a folder name; got the option \"{}\" (for a folder of that "
                                     "name write ./{})", a[i + 1], a[i + 1]));
      args.out = a[++i];
    } else if (w == "--check") {
      args.check = true;
    } else if (w == "--reproducible") {
      args.reproducible = true;
    } else if (w == "--quiet" || w == "-q") {
      args.quiet = true;
    } else if (w == "--timing") {
      args.timing = true;
    } else if (w == "--threads" || w == "-j") {
      if (i + 1 >= a.size()) throw UsageError("--threads expects a number of threads (1 or more)");
      const std::string& v = a[++i];
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || n < 1 || n > 256)
        throw UsageError(fmt::format("--threads expects a number of threads from 1 to 256; got \"{}\"", v));
      args.threads = static_cast<int>(n);
    } else if (w == "--plots") {
      args.plots = true;
    } else if (w == "--export") {
      if (i + 1 >= a.size() || a[i + 1] != "wamit")
        throw UsageError(fmt::format("--export expects a format: wamit{}", i + 1 < a.size() ? "; got \"" + a[i + 1] + "\"" : ""));
      args.export_format = a[++i];
    } else if (!w.empty() && w[0] == '-') {
      throw UsageError(fmt::format("unknown option \"{}\" (see seastrip --help)", w));
    } else {
      args.decks.push_back(w);
    }
  }
  if (require_deck && args.decks.empty()) throw UsageError("no deck given (see seastrip --help)");
  if (!require_deck && !args.decks.empty())
    throw UsageError(fmt::format("batch takes its decks from the list; unexpected \"{}\"", args.decks.front()));
  return args;
}

void print_summary(const Diagnostics& diag, const char* what) {
  std::fprintf(stderr, "seastrip: %d error%s, %d warning%s; %s\n", diag.n_errors(), diag.n_errors() == 1 ? "" : "s",
               diag.n_warnings(), diag.n_warnings() == 1 ? "" : "s", what);
}

/// run_deck after a deck that reads without errors: check, or compute, report and write. The run is
/// written into a hidden staging folder and swapped in whole at the end (report::RunFolder); a
/// failure before that leaves the output folder as it was and takes away what the run made.
int compute_and_write(const std::string& path, const fs::path& out_dir, const Args& args, const deck::Deck& deck,
                      Diagnostics& diag) {
  const std::string stem = fs::path(path).stem().string();
  if (args.check) {
    // Building the ship also checks hydrostatic sanity (GM, LCG, mass); it is cheap.
    const auto ship = ch02::build_ship(deck, diag);
    if (!args.quiet) std::fputs(diag.render().c_str(), stderr);
    if (!args.quiet) std::printf("seastrip: %s: deck is valid (%zu stations)\n", path.c_str(), ship.n_sections());
    return 0;
  }
  if (!args.export_format.empty()) {
    const std::string problem = report::wamit_export_problem(deck);
    if (!problem.empty()) throw UsageError(fmt::format("{}: {}", path, problem));
  }
  report::RunFolder folder(out_dir);  // fail before computing (also: a folder that is not a seastrip run)

  std::vector<std::pair<std::string, double>> timings;
  RunOptions run_options;
  run_options.threads = resolve_threads(args.threads);
  run_options.timings = args.timing ? &timings : nullptr;
  const Results results = run_case(deck, diag, run_options);
  report::ReportOptions options;
  options.reproducible = args.reproducible;
  options.deck_name = stem;
  auto files = report::render_outputs(results, deck, diag, options);
  if (!args.export_format.empty()) {  // --export wamit
    for (auto& f : report::render_wamit(results, stem)) files.push_back(std::move(f));
    files.push_back({"rao_export.csv", report::rao_export_csv(results)});
  }
  folder.write(files);
  if (args.timing) {
    double total = 0.0;
    for (const auto& [chapter, seconds] : timings) {
      std::fprintf(stderr, "seastrip: timing: %-34s %9.4f s\n", chapter.c_str(), seconds);
      total += seconds;
    }
    std::fprintf(stderr, "seastrip: timing: %-34s %9.4f s (%u thread%s)\n", "total (ch.2-11)", total,
                 run_options.threads, run_options.threads == 1 ? "" : "s");
  }
  if (args.plots) {  // --plots: data and scripts, then gnuplot when it is on PATH
    const auto plots = report::render_plots(results, options);
    folder.write(plots, "plots");
    if (report::gnuplot_available()) {
      const auto run = report::run_gnuplot(folder.staging() / "plots", plots);  // the figures are part of the run
      if (run.failed > 0)
        std::fprintf(stderr, "seastrip: note: gnuplot failed on %d of %d figures; see %s\n", run.failed, run.scripts,
                     (out_dir / "plots" / "gnuplot.log").string().c_str());
    } else if (!args.quiet) {
      std::fprintf(stderr, "seastrip: note: gnuplot is not on PATH; to draw the figures: cd %s && gnuplot *.gp\n",
                   (out_dir / "plots").string().c_str());
    }
  }
  folder.commit(path);  // the manifest last, then the whole folder swapped in
  if (!args.quiet) {
    std::fputs(diag.render().c_str(), stderr);
    std::printf("seastrip: report written to %s\n", (out_dir / (stem + ".out")).string().c_str());
  }
  return 0;
}

/// Read, check, run and report one deck. Returns its exit code; messages go to stderr.
int run_deck(const std::string& path, const fs::path& out_dir, const Args& args) {
  Diagnostics diag;
  const deck::Deck deck = deck::read_deck(path, diag);
  if (diag.n_errors() > 0) {
    std::fputs(diag.render().c_str(), stderr);
    print_summary(diag, "no calculation was run (exit code 4)");
    return static_cast<int>(ExitCode::deck);
  }
  // A failure after this point still prints every warning (and error) gathered before it, and a
  // failed run takes away the folders it made (guards issue 27 items 2 and 6; RunFolder does it).
  try {
    return compute_and_write(path, out_dir, args, deck, diag);
  } catch (...) {
    std::fputs(diag.render().c_str(), stderr);
    throw;
  }
}

/// run_deck with the program's exception policy (used for every deck of a batch).
int run_deck_guarded(const std::string& path, const fs::path& out_dir, const Args& args) {
  try {
    return run_deck(path, out_dir, args);
  } catch (const seastrip::Error& e) {
    std::fprintf(stderr, "seastrip: error: %s\n", e.what());
    return static_cast<int>(e.exit_code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seastrip: internal error: %s: %s\n", path.c_str(), e.what());
    return static_cast<int>(ExitCode::internal);
  }
}

std::vector<std::string> read_list(const std::string& list) {
  std::ifstream f(list);
  if (!f) throw IoError(fmt::format("{}: cannot open the list of decks", list));
  std::vector<std::string> decks;
  std::string line;
  const fs::path base = fs::path(list).parent_path();
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    line.erase(0, line.find_first_not_of(" \t"));
    line.erase(line.find_last_not_of(" \t") + 1);
    if (line.empty()) continue;
    fs::path p = line;
    if (p.is_relative()) p = base / p;
    decks.push_back(p.string());
  }
  if (decks.empty()) throw UsageError(fmt::format("{}: the list of decks is empty", list));
  return decks;
}

int run_many(const std::vector<std::string>& decks, const Args& args) {
  const bool tty = ::isatty(2) != 0;
  int worst = 0;
  std::vector<std::pair<std::string, int>> failed;
  Args quiet = args;
  quiet.quiet = true;
  for (std::size_t i = 0; i < decks.size(); ++i) {
    const std::string stem = fs::path(decks[i]).stem().string();
    const fs::path dir = args.out.empty() ? fs::path(stem) : fs::path(args.out) / stem;
    if (tty) std::fprintf(stderr, "\r[%zu/%zu] %-40s", i + 1, decks.size(), stem.c_str());
    const int rc = run_deck_guarded(decks[i], dir, quiet);
    if (rc != 0) failed.emplace_back(decks[i], rc);
    worst = std::max(worst, rc);
  }
  if (tty) std::fprintf(stderr, "\n");
  std::printf("seastrip: %zu decks, %zu succeeded, %zu failed\n", decks.size(), decks.size() - failed.size(),
              failed.size());
  for (const auto& [d, rc] : failed) std::printf("  failed: %s (exit code %d)\n", d.c_str(), rc);
  return worst;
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
  if (!a.empty() && a[0] == "template") {
    if (a.size() > 2) throw UsageError("template takes at most one file name");
    const std::string text = cli::starter_deck();
    if (a.size() == 1) {
      std::fputs(text.c_str(), stdout);
      return 0;
    }
    const fs::path p = a[1];
    report::write_atomically(p.has_parent_path() ? p.parent_path() : fs::path("."), {{p.filename().string(), text}});
    std::printf("seastrip: starter deck written to %s\n", p.string().c_str());
    return 0;
  }
  if (!a.empty() && a[0] == "batch") {
    if (a.size() < 2) throw UsageError("batch expects a file listing one deck per line");
    const Args args = parse_args(std::vector<std::string>(a.begin() + 2, a.end()), false);
    return run_many(read_list(a[1]), args);
  }
  const Args args = parse_args(a);
  if (args.decks.size() > 1) return run_many(args.decks, args);
  const std::string& path = args.decks.front();
  const fs::path out_dir = args.out.empty() ? fs::path(fs::path(path).stem()) : fs::path(args.out);
  return run_deck(path, out_dir, args);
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
