// report/ch11_report.cpp — "11. STATISTICS IN IRREGULAR WAVES", statistics.csv and events.csv.
#include <cmath>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/dof.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";
using ch11::grid_warning_level;

using Key = ch11::ResponseKey;
/// The roll linearisation of each sea state, speed and heading.
std::string roll_part(const Results& r) {
  if (r.statistics.roll.empty()) return {};
  std::string out =
      "\n ROLL DAMPING LINEARISED IN IRREGULAR SEAS (R815 ch.4.2 equivalent linearisation, ch.11)\n"
      " The viscous roll damping of ch.4 is evaluated at the amplitude PHI_A, iterated until PHI_A equals the\n"
      " significant roll amplitude PHI_1/3 = 2 sqrt(m0) of the motions it gives (secant steps in a bisection\n"
      " bracket, from START = ROLL_AMPLITUDE); tolerance relative, not finer than 1e-5 rad. CONV 0: not converged.\n"
      " Every response of that sea state, speed and heading (motions, points, ch.8 loads, ch.9 added resistance)\n"
      " is computed from these motions.\n";
  const Table t({{"SPEED", "m/s", 8, 3, 'F'},
                 {"HEADING", "deg", 9, 1, 'F'},
                 {"START", "deg", 9, 3, 'F'},
                 {"PHI_A", "deg", 9, 3, 'F'},
                 {"PHI_1/3", "deg", 9, 3, 'F'},
                 {"ITER", "-", 6, 0, 'I'},
                 {"CONV", "-", 6, 0, 'I'}});
  for (std::size_t s = 0; s < r.spectra.size(); ++s) {
    out += fmt::format("\n SEA STATE {}\n\n", r.spectra[s].spec.name);
    out += t.header();
    for (const auto& e : r.statistics.roll)
      if (e.sea_state == s)
        out += t.row({e.speed_ms, rad_to_deg(e.heading_rad), rad_to_deg(e.start), rad_to_deg(e.roll_amplitude),
                      rad_to_deg(e.significant_roll), e.iterations, e.converged ? 1 : 0});
  }
  return out;
}

/// The convergence check of the frequency grid (issue 17), per sea state, speed and heading.
std::string grid_part(const Results& r) {
  bool any = false;
  for (const auto& e : r.statistics.responses) any = any || e.stats.grid_change >= 0.0;
  if (!any) return {};
  std::string out = fmt::format(
      "\n FREQUENCY GRID CHECK: the motions are solved on the program's own grid (the run's frequencies plus clusters\n"
      " around every image of the heave, roll and pitch natural frequencies, and the omega_e = 0, band-edge and\n"
      " turning-point frequencies at speed); DM0 = |m0(grid with half the spacing everywhere) - m0| / m0 [%].\n"
      " Every response's value is in statistics.csv (grid_change); WORST: the largest over all responses of G, the\n"
      " points and the ch.8 loads (solved on the same grid). Above {:.0f} % the run gives a warning.\n",
      100.0 * grid_warning_level);
  const Table t({{"HEADING", "deg", 8, 1, 'F'},
                 {"HEAVE", "%", 9, 4, 'F'},
                 {"ROLL", "%", 9, 4, 'F'},
                 {"PITCH", "%", 9, 4, 'F'},
                 {"WORST", "%", 9, 4, 'F'},
                 {"RESPONSE", "", 28, 0, 'S'}});
  const auto& speeds = r.conditions.speeds;
  const auto& headings = r.conditions.headings.headings_rad;
  for (std::size_t s = 0; s < r.spectra.size(); ++s)
    for (std::size_t v = 0; v < speeds.size(); ++v) {
      if (!r.statistics.has(s, v)) continue;
      out += fmt::format("\n SEA STATE {}   SPEED {:.3f} m/s (Fn {:.4f})\n\n", r.spectra[s].spec.name,
                         speeds.speeds_ms[v], speeds.froude[v]);
      out += t.header();
      for (std::size_t h = 0; h < headings.size(); ++h) {
        double c[3]{}, worst = 0.0;
        std::string which;
        static constexpr Dof modes[3] = {Dof::heave, Dof::roll, Dof::pitch};
        for (int m = 0; m < 3; ++m)
          c[m] = 100.0 * std::max(0.0, r.statistics.at(s, v, h, Key::of_motion(modes[m])).stats.grid_change);
        for (const auto& e : r.statistics.responses)
          if (e.sea_state == s && e.speed == v && e.heading == h && e.stats.grid_change * 100.0 > worst) {
            worst = 100.0 * e.stats.grid_change;
            which = e.response;
          }
        out += t.row({rad_to_deg(headings[h]), c[0], c[1], c[2], worst, which});
      }
    }
  return out;
}

/// Motions of G with a noticeable share of m0 in the low-encounter band.
std::string band_part(const Results& r) {
  static constexpr double threshold = 1e-2;
  std::vector<const ch11::StatisticsEntry*> rows, omitted;
  for (const auto& e : r.statistics.responses) {
    if (e.key.kind == Key::Kind::motion && e.stats.low_encounter_fraction > threshold) rows.push_back(&e);
    // The wave energy in the band: the same for every response of a sea state, speed and heading;
    // sway never has restoring, so its entry always leaves the band out.
    if (e.key == Key::of_motion(Dof::sway) && e.stats.low_encounter_excluded && e.stats.band_wave_fraction > 0.0)
      omitted.push_back(&e);
  }
  if (rows.empty() && omitted.empty()) return {};
  const bool ck = r.rao.course_keeping.active();
  std::string out = fmt::format(
      "\n LOW ENCOUNTER FREQUENCY BAND |omega_e| < {:.4f} rad/s = max(ch.5 floor {:.4f}, 2 pi/{:.0f} s)\n"
      " Following and quartering seas at speed: omega_e passes 0 and, without hydrostatic restoring, surge, sway\n"
      " and yaw grow like 1/omega_e^2 there (ch.7 floors omega_e at the ch.5 floor only); their m0 would be set by\n"
      " the frequency grid, not by the sea. Encounter periods above {:.0f} s are course and speed keeping (helmsman,\n"
      " autopilot, propeller), so the band is LEFT OUT of the moments and response spectra of surge, sway{}, their\n"
      " velocities and x, y at the points (accelerations keep it: omega_e^2 |H| stays bounded). Heave, roll and\n"
      " pitch keep it{}.\n",
      r.rao.band_limit, r.coefficients.omega_e_floor, ch07::low_encounter_period, ch07::low_encounter_period,
      ck ? "" : ", yaw", ck ? ", and so does yaw (held by COURSE_KEEPING)" : "");
  if (!omitted.empty()) {
    out +=
        "\n WAVE ENERGY LEFT OUT: OMITTED = share of the wave spectrum's m0 at the wave frequencies whose |omega_e| lies\n"
        " in the band (directions summed with their spreading weights), per sea state, speed and heading (others: 0).\n"
        " The statistics of the responses that leave the band out (EXCLUDED yes below) miss this part of the sea.\n";
    const Table w({{"SEA STATE", "", 12, 0, 'S'},
                   {"SPEED", "m/s", 8, 3, 'F'},
                   {"HEADING", "deg", 9, 1, 'F'},
                   {"OMITTED", "-", 9, 5, 'F'}});
    for (std::size_t sea = 0; sea < r.spectra.size(); ++sea) {
      bool first = true;
      for (const auto* e : omitted) {
        if (e->sea_state != sea) continue;
        if (first) {
          out += '\n';
          out += w.header();
        }
        first = false;
        out += w.row({r.spectra[sea].spec.name, e->speed_ms, rad_to_deg(e->heading_rad), e->stats.band_wave_fraction});
      }
    }
  }
  if (rows.empty()) return out;
  out += fmt::format("\n BAND: share of m0 (band included) that lies in the band. Rows with BAND > {:.3f} only.\n\n",
                     threshold);
  const Table t({{"SEA STATE", "", 12, 0, 'S'},
                 {"SPEED", "m/s", 8, 3, 'F'},
                 {"HEADING", "deg", 9, 1, 'F'},
                 {"RESPONSE", "", 10, 0, 'S'},
                 {"BAND", "-", 8, 4, 'F'},
                 {"EXCLUDED", "", 10, 0, 'S'}});
  out += t.header();
  for (const auto* e : rows)
    out += t.row({r.spectra[e->sea_state].spec.name, e->speed_ms, rad_to_deg(e->heading_rad), e->response,
                  e->stats.low_encounter_fraction, e->stats.low_encounter_excluded ? "yes" : "no"});
  return out;
}

/// Sway and yaw statistics whose m0 comes mostly from near-steady encounter (issue 26).
std::string near_steady_part(const Results& r) {
  std::vector<const ch11::StatisticsEntry*> rows;
  for (const auto& e : r.statistics.responses)
    if (e.stats.near_steady) rows.push_back(&e);
  if (rows.empty()) return {};
  std::string out = fmt::format(
      "\n DOMINATED BY NEAR-STEADY ENCOUNTER: sway and yaw statistics with more than {:.0f} % of m0 from\n"
      " |omega_e| < {:.0f} x {:.4f} rad/s (just outside or, with TRACK_KEEPING / COURSE_KEEPING, inside the band above).\n"
      " There a mode without (or with only the autopilot's) restoring grows like 1/omega_e^2: the value describes the\n"
      " course and track keeping more than the sea (manual ch.11, \"Near-steady encounter\"). SHARE: that part of m0.\n\n",
      100.0 * ch11::near_steady_share, ch11::near_steady_factor, r.rao.band_limit);
  const Table t({{"SEA STATE", "", 12, 0, 'S'},
                 {"SPEED", "m/s", 8, 3, 'F'},
                 {"HEADING", "deg", 9, 1, 'F'},
                 {"RESPONSE", "", 16, 0, 'S'},
                 {"SIGN. AMPL.", "", 12, 4, 'E'},
                 {"UNIT", "", 8, 0, 'S'},
                 {"SHARE", "-", 8, 4, 'F'}});
  out += t.header();
  for (const auto* e : rows)
    out += t.row({r.spectra[e->sea_state].spec.name, e->speed_ms, rad_to_deg(e->heading_rad), e->response,
                  e->stats.significant_amplitude, e->unit, e->stats.near_steady_fraction});
  return out;
}

/// Significant amplitudes at the points of interest.
std::string points_part(const Results& r) {
  const auto& pts = r.point_motions.points;
  if (pts.empty()) return {};
  std::string out =
      "\n POINTS OF INTEREST: significant amplitudes 2 sqrt(m0) of the local motions X, Y, Z, the felt accelerations\n"
      " AX, AY (with the gravity component of the tilted axes, ch.7.2) and AZ, the vertical relative motion S and\n"
      " its velocity VS (ch.7.3, water up positive, no swell-up).\n";
  const Table t({{"POINT", "", 12, 0, 'S'},
                 {"HEADING", "deg", 8, 1, 'F'},
                 {"X", "m", 8, 3, 'F'},
                 {"Y", "m", 8, 3, 'F'},
                 {"Z", "m", 8, 3, 'F'},
                 {"AX", "m/s2", 8, 3, 'F'},
                 {"AY", "m/s2", 8, 3, 'F'},
                 {"AZ", "m/s2", 8, 3, 'F'},
                 {"S", "m", 8, 3, 'F'},
                 {"VS", "m/s", 8, 3, 'F'}});
  using K = Key::Kind;
  const auto& speeds = r.conditions.speeds;
  const auto& headings = r.conditions.headings.headings_rad;
  for (std::size_t s = 0; s < r.spectra.size(); ++s)
    for (std::size_t v = 0; v < speeds.size(); ++v) {
      if (!r.statistics.has(s, v)) continue;
      out += fmt::format("\n SEA STATE {}   SPEED {}\n\n", r.spectra[s].spec.name, speed_text(speeds, v));
      out += t.header();
      for (std::size_t p = 0; p < pts.size(); ++p)
        for (std::size_t h = 0; h < headings.size(); ++h) {
          const Key keys[8] = {Key::of_point(K::point_displacement, p, 0), Key::of_point(K::point_displacement, p, 1),
                               Key::of_point(K::point_displacement, p, 2), Key::of_point(K::point_acceleration, p, 0),
                               Key::of_point(K::point_acceleration, p, 1), Key::of_point(K::point_acceleration, p, 2),
                               Key::of_point(K::relative_motion, p),       Key::of_point(K::relative_velocity, p)};
          double sig[8]{};
          for (int k = 0; k < 8; ++k) sig[k] = r.statistics.at(s, v, h, keys[k]).stats.significant_amplitude;
          out += t.row(
              {pts[p].name, rad_to_deg(headings[h]), sig[0], sig[1], sig[2], sig[3], sig[4], sig[5], sig[6], sig[7]});
        }
    }
  return out;
}

/// Mean added resistance per sea state, both methods.
std::string added_resistance_part(const Results& r) {
  const auto& ar = r.statistics.added_resistance;
  if (ar.empty()) return {};
  std::string out =
      "\n MEAN ADDED RESISTANCE IN IRREGULAR WAVES (R815 ch.11.8): R_AW = 2 int (R_aw/zeta_a^2) S_zeta d omega over\n"
      " the WAVE frequency (ch.9 transfer functions, summed over directions in short-crested seas). RE: radiated\n"
      " energy (Gerritsma & Beukelman), IP: integrated pressure (Boese). See ch.9 for the validity flags.\n";
  const Table t({{"SPEED", "m/s", 8, 3, 'F'},
                 {"HEADING", "deg", 9, 1, 'F'},
                 {"R_AW RE", "kN", 12, 3, 'F'},
                 {"R_AW IP", "kN", 12, 3, 'F'}});
  for (std::size_t s = 0; s < r.spectra.size(); ++s) {
    out += fmt::format("\n SEA STATE {} (H1/3 = {:.3f} m)\n\n", r.spectra[s].spec.name, r.spectra[s].h13);
    out += t.header();
    for (std::size_t i = 0; i + 1 < ar.size(); i += 2) {
      const auto& re = ar[i];
      const auto& ip = ar[i + 1];  // run_statistics: both methods in ch09::all_methods order
      if (re.sea_state != s) continue;
      out += t.row({re.speed_ms, rad_to_deg(re.heading_rad), re.mean / 1e3, ip.mean / 1e3});
    }
  }
  return out;
}
}  // namespace

std::string ch11_part(const Results& r) {
  std::string out = "\n" + double_rule + " 11. STATISTICS IN IRREGULAR WAVES (report 815, ch.11)\n" + double_rule;
  out += fmt::format(
      "\n Motions of G. Moments m_n = int |omega_e|^n |H|^2 S_zeta d omega over the WAVE frequency (exact in\n"
      " following seas, where omega_e(omega) folds), trapezoid on {} uniform points plus the frequencies the\n"
      " motions were solved at (the run's and the program's extra ones around the resonances, see the grid\n"
      " check), |H|^2 linear between the solved frequencies. Significant amplitude 2 sqrt(m0) (rotations in\n"
      " deg); T2 = 2 pi sqrt(m0/m2) in encounter time.\n"
      " E_FRAC: share of the wave m0 inside the frequency range.\n"
      " {} leave out the band |omega_e| < {:.4f} rad/s (no restoring; see the band table).\n"
      "{}"
      " Velocities and accelerations of G and the structural loads at the cuts: statistics.csv only.\n",
      ch11::n_fine, r.rao.course_keeping.active() ? "Surge and sway" : "Surge, sway and yaw", r.rao.band_limit,
      r.statistics.roll.empty()
          ? ""
          : " Roll damping linearised per sea state at the significant roll amplitude (table below): all motions\n"
            " and the point responses use the motions of that linearisation.\n");
  const Table t({{"HEADING", "deg", 8, 1, 'F'},
                 {"SURGE", "m", 9, 3, 'F'},
                 {"SWAY", "m", 9, 3, 'F'},
                 {"HEAVE", "m", 9, 3, 'F'},
                 {"ROLL", "deg", 9, 3, 'F'},
                 {"PITCH", "deg", 9, 3, 'F'},
                 {"YAW", "deg", 9, 3, 'F'},
                 {"T2 HEAVE", "s", 10, 3, 'T'},
                 {"T2 PITCH", "s", 10, 3, 'T'},
                 {"T2 ROLL", "s", 10, 3, 'T'},
                 {"E_FRAC", "-", 8, 4, 'F'}});
  const auto& speeds = r.conditions.speeds;
  const auto& headings = r.conditions.headings.headings_rad;
  for (std::size_t s = 0; s < r.spectra.size(); ++s) {
    const auto& w = r.spectra[s];
    for (std::size_t v = 0; v < speeds.size(); ++v) {
      if (!r.statistics.has(s, v)) continue;
      out += fmt::format("\n SEA STATE {} (H1/3 = {:.3f} m, T1 = {:.3f} s)   SPEED {}\n\n", w.spec.name, w.h13, w.t1,
                         speed_text(speeds, v));
      out += t.header();
      for (std::size_t h = 0; h < headings.size(); ++h) {
        double sig[6]{}, t2[6]{}, frac = 0.0;
        for (Dof d : all_dofs) {
          const auto& e = r.statistics.at(s, v, h, Key::of_motion(d));
          const auto m = static_cast<std::size_t>(idx(d));
          sig[m] = e.stats.significant_amplitude * (is_rotation(d) ? 180.0 / pi : 1.0);
          t2[m] = e.stats.t2;
          frac = e.stats.energy_fraction;
        }
        out += t.row(
            {rad_to_deg(headings[h]), sig[0], sig[1], sig[2], sig[3], sig[4], sig[5], t2[2], t2[4], t2[3], frac});
      }
    }
  }
  out += roll_part(r);
  out += grid_part(r);
  out += band_part(r);
  out += near_steady_part(r);
  out += points_part(r);
  out += added_resistance_part(r);
  if (r.statistics.events.empty()) return out;
  out +=
      "\n GREEN WATER AND SLAMMING AT THE POINTS (Rayleigh; per oscillation P and number per hour N)\n"
      " Green water: relative motion above the effective freeboard (static swell-up subtracted and the relative\n"
      " motion times C_dynamic at points in the entrance; Tasaki 1963). Slamming (Ochi 1964): relative motion\n"
      " above the depth of the point AND relative velocity above v_cr.\n";
  const Table e({{"POINT", "", 12, 0, 'S'},
                 {"EVENT", "", 13, 0, 'S'},
                 {"HEADING", "deg", 9, 1, 'F'},
                 {"LEVEL", "m", 9, 3, 'F'},
                 {"S1/3", "m", 9, 3, 'F'},
                 {"P", "-", 12, 4, 'P'},
                 {"N", "1/h", 12, 4, 'E'}});  // 0 where P prints as 0 (N = P / T2)
  for (std::size_t s = 0; s < r.spectra.size(); ++s)
    for (std::size_t v = 0; v < speeds.size(); ++v) {
      bool first = true;
      for (const auto& ev : r.statistics.events) {
        if (ev.sea_state != s || ev.speed != v) continue;
        if (first) {
          out += fmt::format("\n SEA STATE {}   SPEED {}\n\n", r.spectra[s].spec.name, speed_text(speeds, v));
          out += e.header();
          first = false;
        }
        out += e.row({ev.point, ev.event, rad_to_deg(ev.heading_rad), ev.level, ev.significant_amplitude,
                      ev.stats.probability, printed_probability(ev.stats.probability) == 0.0 ? 0.0 : ev.stats.per_hour});
      }
    }
  return out;
}

void statistics_csv(const Results& r, TextOut& out) {
  out += "sea_state,speed_ms,heading_deg,response,m0,m2,significant_amplitude,t1,t2,grid_change,near_steady_share,flag\n";
  // grid_change: |m0(check grid) - m0| / m0 of the frequency grid check (issue 17); empty: not checked.
  // near_steady_share: share of m0 from |omega_e| < 3 x the band limit (sway, yaw; issue 26); flag
  // "near_steady" above one half: dominated by near-steady encounter.
  for (const auto& e : r.statistics.responses)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", r.spectra[e.sea_state].spec.name,
                       csv_number(e.speed_ms), csv_number(rad_to_deg(e.heading_rad)), e.response,
                       csv_number(e.stats.moments.m0), csv_number(e.stats.moments.m2),
                       csv_number(e.stats.significant_amplitude), csv_number(e.stats.t1), csv_number(e.stats.t2),
                       e.stats.grid_change >= 0.0 ? csv_number(e.stats.grid_change) : std::string(),
                       e.stats.near_steady_fraction >= 0.0 ? csv_number(e.stats.near_steady_fraction) : std::string(),
                       e.stats.near_steady ? "near_steady" : "");
}

std::string statistics_csv(const Results& r) {
  return render_text([&](TextOut& o) { statistics_csv(r, o); });
}

void added_resistance_irregular_csv(const Results& r, TextOut& out) {
  out += "sea_state,speed_ms,heading_deg,method,mean_raw\n";
  for (const auto& e : r.statistics.added_resistance)
    out += fmt::format("{},{},{},{},{}\n", r.spectra[e.sea_state].spec.name, csv_number(e.speed_ms),
                       csv_number(rad_to_deg(e.heading_rad)), ch09::name(e.method), csv_number(e.mean));
}

std::string added_resistance_irregular_csv(const Results& r) {
  return render_text([&](TextOut& o) { added_resistance_irregular_csv(r, o); });
}

void events_csv(const Results& r, TextOut& out) {
  out += "sea_state,speed_ms,heading_deg,point,event,level_m,probability,per_hour\n";
  for (const auto& e : r.statistics.events)
    out += fmt::format("{},{},{},{},{},{},{},{}\n", r.spectra[e.sea_state].spec.name, csv_number(e.speed_ms),
                       csv_number(rad_to_deg(e.heading_rad)), e.point, e.event, csv_number(e.level),
                       csv_number(printed_probability(e.stats.probability)),
                       csv_number(printed_probability(e.stats.probability) == 0.0 ? 0.0 : e.stats.per_hour));
}

std::string events_csv(const Results& r) {
  return render_text([&](TextOut& o) { events_csv(r, o); });
}

}  // namespace seastrip::report
