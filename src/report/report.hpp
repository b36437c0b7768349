// report/report.hpp — the fixed-format report (<deck>.out) and the CSV files of a run.
// Writers compute nothing new: they format the chapter results.
#pragma once

#include <array>
#include <complex>
#include <filesystem>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "deck/deck.hpp"
#include "pipeline.hpp"
#include "report/text_out.hpp"

namespace seastrip::report {

struct ReportOptions {
  bool reproducible = false;  ///< fixed banner: no date, no host (for golden outputs)
  std::string deck_name;      ///< stem of the deck file, names the .out file
};

struct OutputFile {
  std::string name;     ///< file name inside the output folder
  std::string content;  ///< complete text
};

/// Everything a run writes, rendered in memory (tests; a run streams them with write_outputs).
std::vector<OutputFile> render_outputs(const Results& results, const deck::Deck& deck, const Diagnostics& diag,
                                       const ReportOptions& options);

/// Everything a run writes, file after file into `sink` (issue 25: a CSV file is written to its
/// temporary file in chunks while it is produced; the report's parts are held until its contents
/// list, which gives their line numbers, is known). The same text as render_outputs.
void write_outputs(const Results& results, const deck::Deck& deck, const Diagnostics& diag,
                   const ReportOptions& options, OutputSink& sink);

/// Create `dir` if needed and check that it can be written. Throws IoError before any computing.
/// Returns the folders it made, outermost first (for remove_empty_folders when the run fails).
std::vector<std::filesystem::path> prepare_output_dir(const std::filesystem::path& dir);

/// Remove the given folders, innermost first, while they are empty (a failed run leaves no empty
/// output folder behind; a folder holding anything is kept).
void remove_empty_folders(const std::vector<std::filesystem::path>& folders);

/// Write all files to temporary names in `dir`, fsync each, then rename each into place and fsync
/// the folder, so that a failed run leaves earlier results intact and a power cut cannot leave an
/// empty file under a final name. Throws IoError naming the final file and the reason (errno).
void write_atomically(const std::filesystem::path& dir, const std::vector<OutputFile>& files);

// Parts, one per report chapter (used by render_outputs; exposed for tests).
std::string banner(const Results& r, const deck::Deck& deck, const ReportOptions& options);
/// Conventions and the run's options that change what the numbers mean (low-encounter band, course keeping).
std::string conventions_block(const Results& r);
/// The summary (ch.7 peaks and natural periods, Results::motion_summary of ch07::summarise), first after the contents.
std::string summary_part(const Results& r);
std::string echo_part(const deck::Deck& deck);
std::string ch02_part(const Results& r);
std::string ch03_lewis_part(const Results& r);
std::string ch03_coefficients_part(const Results& r);

std::string hydrostatics_csv(const Results& r);
void hydrostatics_csv(const Results& r, TextOut& out);
std::string sections_csv(const Results& r);
void sections_csv(const Results& r, TextOut& out);
std::string section_coefficients_csv(const Results& r);
void section_coefficients_csv(const Results& r, TextOut& out);
std::string ch04_part(const Results& r);         // ch.4 (viscous damping)
std::string roll_damping_csv(const Results& r);  // ch.4
void roll_damping_csv(const Results& r, TextOut& out);

// ch.5-7
std::string ch05_part(const Results& r);
std::string ch06_part(const Results& r);
std::string ch07_part(const Results& r);
std::string coefficients_csv(const Results& r);
void coefficients_csv(const Results& r, TextOut& out);
std::string wave_loads_csv(const Results& r);
void wave_loads_csv(const Results& r, TextOut& out);
std::string rao_csv(const Results& r);
void rao_csv(const Results& r, TextOut& out);
std::string points_csv(const Results& r);
void points_csv(const Results& r, TextOut& out);
/// Relative motion at the points, with the swell-up of Results::swell_up (SWELL_UP: at points in the
/// entrance x >= L_pp - L_E the dynamic factor multiplies the amplitude and the static rise is given) [R815 ch.11.5].
std::string relative_motions_csv(const Results& r);
void relative_motions_csv(const Results& r, TextOut& out);
/// Phase [deg] in (-180, 180] of a complex amplitude; 0 when |v| <= 1e-12 amplitude_scale.
double phase_deg(std::complex<double> v, double amplitude_scale);
/// |v|, or 0 when it is at round-off level (<= 1e-12 amplitude_scale): noise is never printed,
/// so outputs agree between compilers where the physics gives exactly zero.
double printed_amplitude(std::complex<double> v, double amplitude_scale);
/// v, or 0 when |v| <= 1e-12 scale (a real quantity that is zero up to round-off, e.g. the added
/// resistance of a symmetric case or the still-water correction of a barge in equilibrium).
double printed_value(double v, double scale);

// ch.8 (structural loads): empty part / no files when the loads were not computed
std::string ch08_part(const Results& r);
std::string loads_csv(const Results& r);
void loads_csv(const Results& r, TextOut& out);
std::string still_water_loads_csv(const Results& r);
void still_water_loads_csv(const Results& r, TextOut& out);

// ch.9 (added resistance)
std::string ch09_part(const Results& r);
std::string added_resistance_csv(const Results& r);
void added_resistance_csv(const Results& r, TextOut& out);

// ch.10-11 (spectra and statistics)
std::string ch10_part(const Results& r);
std::string ch11_part(const Results& r);
std::string spectra_csv(const Results& r);
void spectra_csv(const Results& r, TextOut& out);
std::string statistics_csv(const Results& r);
void statistics_csv(const Results& r, TextOut& out);
std::string events_csv(const Results& r);
void events_csv(const Results& r, TextOut& out);
std::string added_resistance_irregular_csv(const Results& r);
void added_resistance_irregular_csv(const Results& r, TextOut& out);

/// "6.173 m/s = 12 kn (Fn = 0.2000)": speed s of the run in m/s (3 decimals) and, when the deck
/// gave knots, in knots as given; always its Froude number (issue 18 item 9).
std::string speed_text(const SpeedGrid& speeds, std::size_t s);

/// CSV number: shortest form that reads back to 10 significant digits; throws on NaN/Inf.
std::string csv_number(double v);

}  // namespace seastrip::report
