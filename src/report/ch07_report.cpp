// report/ch07_report.cpp — "7. TRANSFER FUNCTIONS OF THE SHIP MOTIONS", rao.csv, points.csv and
// relative_motions.csv.
#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "ch11_statistics/ch11_statistics.hpp"
#include "core/constants.hpp"
#include "core/dof.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";

/// The modes of (s, h, w) without a physical response (ch07::Rao::physical), upper case, or "".
std::string not_physical_modes(const ch07::Rao& rao, std::size_t s, std::size_t h, std::size_t w) {
  std::string modes;
  for (Dof d : all_dofs)
    if (!rao.physical(idx(d), s, h, w)) {
      std::string n(name(d));
      for (char& ch : n) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      modes += (modes.empty() ? "" : " ") + n;
    }
  return modes;
}

/// A table row with "  <- NOT PHYSICAL: SURGE SWAY ..." appended in the low-encounter band.
std::string mark_not_physical(const ch07::Rao& rao, std::size_t s, std::size_t h, std::size_t w, std::string row) {
  const std::string modes = not_physical_modes(rao, s, h, w);
  if (modes.empty()) return row;
  row.insert(row.size() - 1, "  <- NOT PHYSICAL: " + modes);  // before the line end
  return row;
}

/// The explanation of the marks, printed only when some entry is in the band.
std::string band_note(const Results& r) {
  const auto& rao = r.rao;
  bool any = false;
  for (std::size_t s = 0; s < rao.axes->n_speeds() && !any; ++s)
    for (std::size_t h = 0; h < rao.axes->n_headings() && !any; ++h)
      for (std::size_t w = 0; w < rao.axes->n_frequencies() && !any; ++w)
        any = !not_physical_modes(rao, s, h, w).empty();
  if (!any) return {};
  return fmt::format(
      " NOT PHYSICAL: |omega_e| < {:.4f} rad/s (encounter period > {:.0f} s). {} have no restoring and\n"
      " strip theory no manoeuvring lift, so the linear response there grows like 1/omega_e^2 (solved at the ch.5\n"
      " floor {:.4f} rad/s) and is no seakeeping result: in reality the helmsman or autopilot and the propeller set\n"
      " it. These values are flagged physical = 0 in rao.csv, marked in the plots, left out of ch.11.{}\n",
      rao.band_limit, ch07::low_encounter_period,
      rao.course_keeping.active() ? "Surge and sway" : "Surge, sway and yaw", r.coefficients.omega_e_floor,
      rao.course_keeping.active() ? " Yaw is held\n by the COURSE_KEEPING autopilot (see CONVENTIONS)." : "");
}
}  // namespace

std::string ch07_part(const Results& r) {
  const auto& rao = r.rao;
  std::string out = "\n" + double_rule + " 7. TRANSFER FUNCTIONS OF THE SHIP MOTIONS (report 815, ch.7)\n" + double_rule;
  out +=
      "\n Motions of G per unit wave amplitude: x = x_a cos(omega_e t + eps), eps relative to the wave elevation at G.\n"
      " Rotations per wave slope k*zeta_a. For omega_e < 0 (following seas) x = x_a cos(|omega_e| t - eps).\n"
      " Restrained modes are zero. Damping: potential (ch.5) plus viscous surge and roll (ch.4).\n";
  out += band_note(r);
  if (rao.wave_amplitude > 0.0) {
    int max_it = 0;
    long sum_it = 0, n_it = 0;
    for (int it : rao.roll_iterations) {
      max_it = std::max(max_it, it);
      if (it > 0) {
        sum_it += it;
        ++n_it;
      }
    }
    out += fmt::format(
        " Roll damping linearised by iteration at wave amplitude zeta_a = {:.3f} m: {} solves iterated, "
        "mean {:.1f} and at most {} iterations, {} not converged.\n",
        rao.wave_amplitude, n_it, n_it > 0 ? static_cast<double>(sum_it) / static_cast<double>(n_it) : 0.0, max_it,
        rao.n_not_converged);
  } else {
    out += " Roll damping linearised at the fixed roll amplitude of ch.4 (no WAVE_AMPLITUDE card).\n";
  }
  const Table t({{"OMEGA", "rad/s", 8, 4, 'F'},
                 {"OMEGA_E", "rad/s", 9, 4, 'F'},
                 {"L/LPP", "-", 8, 3, 'F'},
                 {"SURGE", "m/m", 9, 4, 'F'},
                 {"EPS", "deg", 7, 1, 'F'},
                 {"SWAY", "m/m", 9, 4, 'F'},
                 {"EPS", "deg", 7, 1, 'F'},
                 {"HEAVE", "m/m", 9, 4, 'F'},
                 {"EPS", "deg", 7, 1, 'F'},
                 {"ROLL", "rad/rad", 10, 4, 'F'},
                 {"EPS", "deg", 7, 1, 'F'},
                 {"PITCH", "rad/rad", 10, 4, 'F'},
                 {"EPS", "deg", 7, 1, 'F'},
                 {"YAW", "rad/rad", 10, 4, 'F'},
                 {"EPS", "deg", 7, 1, 'F'}});
  for (std::size_t s = 0; s < rao.axes->n_speeds(); ++s)
    for (std::size_t h = 0; h < rao.axes->n_headings(); ++h) {
      out += fmt::format(
          "\n SPEED {}   WAVE HEADING {:.1f} deg   (ROLL, PITCH, YAW: "
          "amplitude / (k zeta_a))\n",
          speed_text(r.conditions.speeds, s), rad_to_deg(rao.axes->headings_rad[h]));
      out += t.header();
      for (std::size_t w = 0; w < rao.axes->n_frequencies(); ++w) {
        const auto& m = rao.at(s, h, w);
        const double k = rao.axes->wave_numbers[w];
        const double lam = 2.0 * pi / k / r.ship.lpp;
        auto a = [&](int j) { return std::abs(m(j)) / (j >= 3 ? k : 1.0); };
        auto p = [&](int j) { return phase_deg(m(j), j >= 3 ? k : 1.0); };
        std::string row = t.row({rao.axes->omegas[w], rao.axes->encounter_frequency(s, h, w), lam, a(0), p(0), a(1),
                                 p(1), a(2), p(2), a(3), p(3), a(4), p(4), a(5), p(5)});
        out += mark_not_physical(rao, s, h, w, std::move(row));
      }
    }
  if (!r.point_motions.points.empty()) {
    out +=
        "\n LOCAL MOTIONS AT THE POINTS OF INTEREST (report 815, ch.7.2-7.3): see points.csv and "
        "relative_motions.csv\n";
    const Table tp({{"POINT", "", 12, 0, 'S'}, {"X", "m", 10, 3, 'F'}, {"Y", "m", 10, 3, 'F'}, {"Z", "m", 10, 3, 'F'}});
    out += "\n";
    out += tp.header();
    for (const auto& pt : r.point_motions.points) out += tp.row({pt.name, pt.x, pt.y, pt.z});
    const Table tr({{"OMEGA", "rad/s", 8, 4, 'F'},
                    {"OMEGA_E", "rad/s", 9, 4, 'F'},
                    {"Z_P", "m/m", 9, 4, 'F'},
                    {"EPS", "deg", 7, 1, 'F'},
                    {"AZ_P", "1/s2", 10, 4, 'F'},
                    {"AY_FELT", "1/s2", 10, 4, 'F'},
                    {"EPS", "deg", 7, 1, 'F'},
                    {"S_REL", "m/m", 9, 4, 'F'},
                    {"EPS", "deg", 7, 1, 'F'}});
    for (std::size_t i = 0; i < r.point_motions.points.size(); ++i)
      for (std::size_t s = 0; s < rao.axes->n_speeds(); ++s)
        for (std::size_t h = 0; h < rao.axes->n_headings(); ++h) {
          out += fmt::format("\n POINT {}   SPEED {}   WAVE HEADING {:.1f} deg (per unit wave amplitude)\n",
                             r.point_motions.points[i].name, speed_text(r.conditions.speeds, s),
                             rad_to_deg(rao.axes->headings_rad[h]));
          out += tr.header();
          for (std::size_t w = 0; w < rao.axes->n_frequencies(); ++w) {
            const auto& q = r.point_motions.response[i][rao.axes->flat(s, h, w)];
            out += tr.row({rao.axes->omegas[w], rao.axes->encounter_frequency(s, h, w), std::abs(q.displacement(2)),
                           phase_deg(q.displacement(2), 1.0), std::abs(q.acceleration(2)),
                           std::abs(q.felt_acceleration(1)), phase_deg(q.felt_acceleration(1), 1.0),
                           std::abs(q.relative_motion), phase_deg(q.relative_motion, 1.0)});
          }
        }
  }
  return out;
}

void rao_csv(const Results& r, TextOut& out) {
  // amplitude per metre wave amplitude (m/m; rad/m for rotations, named in amplitude_unit) and the same
  // with rotations in deg/m (amplitude_deg, the plots' unit; translations m/m); phase_deg: x = x_a
  // cos(omega_e t + eps) relative to the wave elevation at G; omega_e signed. rao_export.csv uses the
  // same units (issue 18 item 10). physical: 0 in the low-encounter band for a mode without
  // restoring (ch07::Rao::physical), else 1.
  out +=
      "speed_ms,froude,heading_deg,omega,omega_e,wave_length,dof,amplitude,amplitude_unit,phase_deg,"
      "amplitude_deg,physical\n";
  const auto& rao = r.rao;
  for (std::size_t s = 0; s < rao.axes->n_speeds(); ++s)
    for (std::size_t h = 0; h < rao.axes->n_headings(); ++h)
      for (std::size_t w = 0; w < rao.axes->n_frequencies(); ++w) {
        const auto& m = rao.at(s, h, w);
        const double k = rao.axes->wave_numbers[w];
        for (Dof d : all_dofs) {
          const auto v = m(idx(d));
          const double amp = printed_amplitude(v, is_rotation(d) ? k : 1.0);
          out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_number(rao.axes->speeds_ms[s]),
                             csv_number(rao.axes->froude[s]), csv_number(rad_to_deg(rao.axes->headings_rad[h])),
                             csv_number(rao.axes->omegas[w]), csv_number(rao.axes->encounter_frequency(s, h, w)),
                             csv_number(2.0 * pi / k), name(d), csv_number(amp), is_rotation(d) ? "rad/m" : "m/m",
                             csv_number(phase_deg(v, is_rotation(d) ? k : 1.0)),
                             csv_number(is_rotation(d) ? rad_to_deg(amp) : amp), rao.physical(idx(d), s, h, w) ? 1 : 0);
        }
      }
}

std::string rao_csv(const Results& r) {
  return render_text([&](TextOut& o) { rao_csv(r, o); });
}

void points_csv(const Results& r, TextOut& out) {
  // One row per point, speed, heading, frequency and component (x, y, z in ship axes):
  // displacement [m/m], kinematic acceleration [m/s^2/m] and felt acceleration (with the gravity
  // component -g theta in x, +g phi in y) [m/s^2/m], amplitude and phase [deg] relative to the wave at G.
  out +=
      "point,speed_ms,heading_deg,omega,omega_e,component,displacement,displacement_phase_deg,acceleration,"
      "acceleration_phase_deg,felt_acceleration,felt_acceleration_phase_deg\n";
  const auto& rao = r.rao;
  const char* comp[3] = {"x", "y", "z"};
  for (std::size_t i = 0; i < r.point_motions.points.size(); ++i)
    for (std::size_t s = 0; s < rao.axes->n_speeds(); ++s)
      for (std::size_t h = 0; h < rao.axes->n_headings(); ++h)
        for (std::size_t w = 0; w < rao.axes->n_frequencies(); ++w) {
          const auto& q = r.point_motions.response[i][rao.axes->flat(s, h, w)];
          for (int c = 0; c < 3; ++c)
            out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", r.point_motions.points[i].name,
                               csv_number(rao.axes->speeds_ms[s]), csv_number(rad_to_deg(rao.axes->headings_rad[h])),
                               csv_number(rao.axes->omegas[w]), csv_number(rao.axes->encounter_frequency(s, h, w)),
                               comp[c], csv_number(std::abs(q.displacement(c))),
                               csv_number(phase_deg(q.displacement(c), 1.0)), csv_number(std::abs(q.acceleration(c))),
                               csv_number(phase_deg(q.acceleration(c), 1.0)),
                               csv_number(std::abs(q.felt_acceleration(c))),
                               csv_number(phase_deg(q.felt_acceleration(c), 1.0)));
        }
}

std::string points_csv(const Results& r) {
  return render_text([&](TextOut& o) { points_csv(r, o); });
}

void relative_motions_csv(const Results& r, TextOut& out) {
  // Vertical relative motion s_P = zeta(x_P, y_P) - z_P (water rising relative to the point = +),
  // amplitude [m/m] and phase [deg] relative to the wave at G; relative velocity amplitude |omega_e| s_a [1/s].
  // With swell-up (Tasaki 1963, as in ch.11, SWELL_UP card; ch11::PointSwellUp of the run) at points in the
  // entrance x >= L_pp - L_E: amplitude_swell_up = C_dynamic s_a [m/m] and static_swell_up = C_static (B/L_E)
  // V^2/g [m] (a mean rise of the water at the bow, independent of the wave amplitude); elsewhere
  // amplitude_swell_up = s_a, 0.
  out +=
      "point,speed_ms,heading_deg,omega,omega_e,amplitude,phase_deg,velocity_amplitude,amplitude_swell_up,"
      "static_swell_up\n";
  const auto& rao = r.rao;
  const ch11::PointSwellUp& sw = r.swell_up;
  for (std::size_t i = 0; i < r.point_motions.points.size(); ++i) {
    for (std::size_t s = 0; s < rao.axes->n_speeds(); ++s) {
      const double stat = sw.static_rise.at(i).at(s);
      const double dyn = sw.dynamic_factor.at(i);
      for (std::size_t h = 0; h < rao.axes->n_headings(); ++h)
        for (std::size_t w = 0; w < rao.axes->n_frequencies(); ++w) {
          const std::size_t f = rao.axes->flat(s, h, w);
          const auto& q = r.point_motions.response[i][f];
          out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", r.point_motions.points[i].name,
                             csv_number(rao.axes->speeds_ms[s]), csv_number(rad_to_deg(rao.axes->headings_rad[h])),
                             csv_number(rao.axes->omegas[w]), csv_number(rao.axes->omega_e[f]),
                             csv_number(std::abs(q.relative_motion)), csv_number(phase_deg(q.relative_motion, 1.0)),
                             csv_number(std::abs(rao.axes->omega_e[f]) * std::abs(q.relative_motion)),
                             csv_number(dyn * std::abs(q.relative_motion)), csv_number(stat));
        }
    }
  }
}

std::string relative_motions_csv(const Results& r) {
  return render_text([&](TextOut& o) { relative_motions_csv(r, o); });
}

}  // namespace seastrip::report
