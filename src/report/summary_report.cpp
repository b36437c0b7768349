// report/summary_report.cpp — the summary at the head of the report (issue 18 item 8): per speed the
// natural periods of heave, pitch and roll, and per heading the peak of each transfer function.
// The numbers are ch07::summarise's (Results::motion_summary); this file only formats them.
#include <fmt/format.h>

#include "ch07_motions/ch07_motions.hpp"
#include "core/constants.hpp"
#include "core/dof.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
std::string period_text(const ch07::NaturalPeriod& p) {
  if (p.period == 0.0) return "-";
  return fmt::format("{:.3f} s{}", p.period, p.inside ? "" : "*");
}
}  // namespace

std::string summary_part(const Results& r) {
  const ch07::MotionSummary& sm = r.motion_summary;
  std::string out = "\n SUMMARY OF THE TRANSFER FUNCTIONS (report 815, ch.7; details in part 7)\n";
  out +=
      " Peak: the largest amplitude over the run's wave frequencies, per unit wave amplitude; ROLL, PITCH,\n"
      " YAW per wave slope k zeta_a [rad/rad] as in part 7. 'end' = at the first or last frequency (the\n"
      " maximum may lie outside the run). Responses that are zero at every frequency are left out.\n"
      " Natural periods: undamped and uncoupled, T = 2 pi / omega_n, omega_n^2 = c_ii / (m_ii + a_ii(omega_n))\n"
      " with a_ii at the encounter frequency (ch.5); * = omega_n outside the run's encounter frequencies\n"
      " (a_ii of the nearest one); - = no restoring.\n";
  const Table t({{"HEADING", "deg", 9, 1, 'F'},
                 {"MOTION", "", 8, 0, 'S'},
                 {"PEAK", "", 10, 4, 'F'},
                 {"UNIT", "", 9, 0, 'S'},
                 {"OMEGA", "rad/s", 9, 4, 'F'},
                 {"OMEGA_E", "rad/s", 9, 4, 'F'},
                 {"L/LPP", "-", 8, 3, 'F'},
                 {"", "", 5, 0, 'S'}});
  for (std::size_t s = 0; s < r.rao.axes->n_speeds(); ++s) {
    out += fmt::format("\n SPEED {}   natural periods: heave {}, pitch {}, roll {}\n\n",
                       speed_text(r.conditions.speeds, s), period_text(sm.heave.at(s)), period_text(sm.pitch.at(s)),
                       period_text(sm.roll.at(s)));
    out += t.header();
    for (std::size_t h = 0; h < r.rao.axes->n_headings(); ++h)
      for (Dof d : all_dofs) {
        const ch07::RaoPeak& p = sm.peaks[s][h][idx(d)];
        if (p.omega == 0.0) continue;
        out += t.row({rad_to_deg(r.rao.axes->headings_rad[h]), std::string(name(d)), p.amplitude,
                      is_rotation(d) ? "rad/rad" : "m/m", p.omega, p.omega_e, p.wave_length_ratio,
                      p.at_end ? "end" : ""});
      }
  }
  return out;
}

}  // namespace seastrip::report
