// report/plots.hpp — figures of a run (command-line option --plots): for every figure a data file
// (<name>.dat, whitespace columns, '#' header lines) and a gnuplot script (<name>.gp) that writes
// <name>.png and <name>.svg. The files are rendered in memory (written like the other outputs, into
// DIR/plots/), then gnuplot is run on the scripts when it is on PATH. Figures
// (manual/outputs_and_exports.md):
// (<V> is the speed in the deck's unit: V10kn, V5.144ms or Fn0.2; <mu> the heading: mu180)
//   rao_<dof>_<V>                RAO amplitude vs omega, lambda/L and (V > 0) omega_e, and phase vs omega,
//                                one curve per heading where the response is not zero
//   coefficients_2d_station<n>_x<x>m  2-D added mass and damping (non-dimensional) vs xi, aft/mid/fore
//   wave_spectra                 S_zeta(omega) of every sea state (when SPECTRUM cards exist)
//   response_spectra_<sea>_<V>_<mu>  S_r(omega) = |H|^2 S_zeta of the six motions (sea: the SPECTRUM name)
//   loads_<V>                    vertical bending moment and shear amplitude vs x at each heading's peak
//                                frequency (when the ch.8 loads were computed)
//   added_resistance_<V>         sigma_aw vs lambda/L, both methods, one curve per heading and method
// Plots compute nothing: they draw the chapters' results (the response spectra as ch.11 returns them,
// ch11::SpectrumRecord::density, the densities its moments integrate) and choose only the peak
// frequency of the loads figure.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline.hpp"
#include "report/report.hpp"

namespace seastrip::report {

/// Data and script files of every figure (names without folder, to be written into DIR/plots/).
std::vector<OutputFile> render_plots(const Results& results, const ReportOptions& options);

/// Is `gnuplot` on PATH (`command -v gnuplot`)?
bool gnuplot_available();

struct GnuplotRun {
  int scripts = 0;  ///< scripts given to gnuplot
  int failed = 0;   ///< scripts for which gnuplot returned non-zero (messages in gnuplot.log)
};

/// Run `gnuplot <name>.gp` in `plots_dir` for every .gp file of `files`, one process per script,
/// up to `max_parallel` at once (the run's --threads); gnuplot's messages go to
/// plots_dir/gnuplot.log, by script (no file when there are none). Never throws for a failing
/// script; the caller prints a note.
GnuplotRun run_gnuplot(const std::filesystem::path& plots_dir, const std::vector<OutputFile>& files,
                       unsigned max_parallel = 1);

}  // namespace seastrip::report
