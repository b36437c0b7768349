// report/export_wamit.hpp — export of a run in WAMIT's numeric output formats (command-line option
// --export wamit) and a self-describing RAO table (rao_export.csv).
//
// WAMIT files (no speed in the format: the zero-speed results are exported; a run without V = 0 is
// refused). Non-dimensional as WAMIT writes them, length scale ULEN (default 1 m), rho of the deck,
// A = 1 m wave amplitude; the body origin is seastrip's centre of gravity G (x_G, 0, KG); headings
// beta = seastrip's mu (both measured from +x to the direction the waves travel, towards +y);
// phases lead, relative to the incident wave at the origin (G), X(t) = Re{X e^{i omega t}}:
//   <deck>.1    PER I J Abar Bbar     Abar = A_ij/(rho ULEN^k), Bbar = B_ij/(rho omega ULEN^k),
//                                    k = 3 (i,j <= 3), 4 (one of i,j > 3), 5 (both > 3)
//   <deck>.3    PER BETA I Mod Pha Re Im   Xbar = X_i/(rho g A ULEN^m), m = 2 (i <= 3), 3 (i > 3)
//   <deck>.4    PER BETA I Mod Pha Re Im   xibar = xi_i/(A/ULEN^n), n = 0 (i <= 3), 1 (i > 3)
//   <deck>.hst  I J Cbar                   Cbar = C_ij/(rho g ULEN^k), k = 2, 3, 4 as for .1 minus 1
// PER = 2 pi/omega [s]; I, J = 1..6 (surge, sway, heave, roll, pitch, yaw); all 36 (or 6) entries are
// written. B is the potential damping of ch.5 (the ch.4 viscous roll and surge damping are not in
// .1 but are in the motions of .4). Every difference from seastrip's own conventions is listed in
// manual/conventions.md.
#pragma once

#include <string>
#include <vector>

#include "deck/deck.hpp"
#include "pipeline.hpp"
#include "report/report.hpp"

namespace seastrip::report {

struct WamitOptions {
  double ulen = 1.0;  ///< WAMIT's length scale ULEN [m]
};

/// Why the deck cannot be exported to WAMIT (empty when it can): it has no zero speed.
std::string wamit_export_problem(const deck::Deck& deck);

/// <deck>.1, <deck>.3, <deck>.4, <deck>.hst of the zero-speed results. Throws UsageError when the
/// run has no zero speed.
std::vector<OutputFile> render_wamit(const Results& results, const std::string& deck_name,
                                     const WamitOptions& options = {});

/// RAO table of every speed, heading and frequency with a comment block of its conventions.
std::string rao_export_csv(const Results& results);

}  // namespace seastrip::report
