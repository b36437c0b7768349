// report/ch11_report.cpp — "11. STATISTICS IN IRREGULAR WAVES", statistics.csv and events.csv.
#include <cmath>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";

bool is_rotation_unit(const std::string& unit) { return unit == "rad"; }

/// Entries of one sea state and speed, in table order.
std::vector<const ch11::StatisticsEntry*> block(const Results& r, std::size_t sea, double speed) {
  std::vector<const ch11::StatisticsEntry*> v;
  for (const auto& e : r.statistics.responses)
    if (e.sea_state == sea && e.speed_ms == speed) v.push_back(&e);
  return v;
}

const ch11::StatisticsEntry* find(const std::vector<const ch11::StatisticsEntry*>& b, const char* response,
                                  double heading) {
  for (const auto* e : b)
    if (e->response == response && e->heading_rad == heading) return e;
  return nullptr;
}
}  // namespace

std::string ch11_part(const Results& r) {
  std::string out = "\n" + double_rule + " 11. STATISTICS IN IRREGULAR WAVES (report 815, ch.11)\n" + double_rule;
  out += fmt::format(
      "\n Motions of G. Moments m_n = int |omega_e|^n |H|^2 S_zeta d omega over the WAVE frequency (exact in\n"
      " following seas, where omega_e(omega) folds), trapezoid on {} points over the transfer functions' range,\n"
      " |H|^2 linear between the run's frequencies. Significant amplitude 2 sqrt(m0) (rotations in deg);\n"
      " T2 = 2 pi sqrt(m0/m2) in encounter time. E_FRAC: share of the wave m0 inside the frequency range.\n",
      ch11::n_fine);
  static constexpr const char* modes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  const Table t({{"HEADING", "deg", 8, 1, 'F'},
                 {"SURGE", "m", 9, 3, 'F'},
                 {"SWAY", "m", 9, 3, 'F'},
                 {"HEAVE", "m", 9, 3, 'F'},
                 {"ROLL", "deg", 9, 3, 'F'},
                 {"PITCH", "deg", 9, 3, 'F'},
                 {"YAW", "deg", 9, 3, 'F'},
                 {"T2 HEAVE", "s", 10, 3, 'F'},
                 {"T2 PITCH", "s", 10, 3, 'F'},
                 {"T2 ROLL", "s", 10, 3, 'F'},
                 {"E_FRAC", "-", 8, 4, 'F'}});
  const auto& speeds = r.conditions.speeds;
  for (std::size_t s = 0; s < r.spectra.size(); ++s) {
    const auto& w = r.spectra[s];
    for (std::size_t v = 0; v < speeds.size(); ++v) {
      const auto b = block(r, s, speeds.speeds_ms[v]);
      if (b.empty()) continue;
      out += fmt::format("\n SEA STATE {} (H1/3 = {:.3f} m, T1 = {:.3f} s)   SPEED {:.3f} m/s (Fn {:.4f})\n\n",
                         w.spec.name, w.h13, w.t1, speeds.speeds_ms[v], speeds.froude[v]);
      out += t.header();
      for (double mu : r.conditions.headings.headings_rad) {
        double sig[6]{}, t2[6]{}, frac = 0.0;
        for (int m = 0; m < 6; ++m) {
          const auto* e = find(b, modes[m], mu);
          if (e == nullptr) continue;
          sig[m] = e->stats.significant_amplitude * (is_rotation_unit(e->unit) ? 180.0 / pi : 1.0);
          t2[m] = e->stats.t2;
          frac = e->stats.energy_fraction;
        }
        out += t.row({rad_to_deg(mu), sig[0], sig[1], sig[2], sig[3], sig[4], sig[5], t2[2], t2[4], t2[3], frac});
      }
    }
  }
  if (r.statistics.events.empty()) return out;
  out += "\n GREEN WATER AND SLAMMING AT THE POINTS (Rayleigh; per oscillation P and number per hour N)\n"
         " Green water: relative motion above the effective freeboard (static swell-up subtracted and the relative\n"
         " motion times C_dynamic at points in the entrance; Tasaki 1963). Slamming (Ochi 1964): relative motion\n"
         " above the depth of the point AND relative velocity above v_cr.\n";
  const Table e({{"POINT", "", 12, 0, 'S'},
                 {"EVENT", "", 13, 0, 'S'},
                 {"HEADING", "deg", 9, 1, 'F'},
                 {"LEVEL", "m", 9, 3, 'F'},
                 {"S1/3", "m", 9, 3, 'F'},
                 {"P", "-", 12, 4, 'E'},
                 {"N", "1/h", 12, 4, 'E'}});
  for (std::size_t s = 0; s < r.spectra.size(); ++s)
    for (std::size_t v = 0; v < speeds.size(); ++v) {
      bool first = true;
      for (const auto& ev : r.statistics.events) {
        if (ev.sea_state != s || ev.speed_ms != speeds.speeds_ms[v]) continue;
        if (first) {
          out += fmt::format("\n SEA STATE {}   SPEED {:.3f} m/s (Fn {:.4f})\n\n", r.spectra[s].spec.name,
                             speeds.speeds_ms[v], speeds.froude[v]);
          out += e.header();
          first = false;
        }
        out += e.row({ev.point, ev.event, rad_to_deg(ev.heading_rad), ev.level, ev.significant_amplitude,
                      ev.stats.probability, ev.stats.per_hour});
      }
    }
  return out;
}

std::string statistics_csv(const Results& r) {
  std::string out = "sea_state,speed_ms,heading_deg,response,m0,m2,significant_amplitude,t1,t2\n";
  for (const auto& e : r.statistics.responses)
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", r.spectra[e.sea_state].spec.name, csv_number(e.speed_ms),
                       csv_number(rad_to_deg(e.heading_rad)), e.response, csv_number(e.stats.moments.m0),
                       csv_number(e.stats.moments.m2), csv_number(e.stats.significant_amplitude),
                       csv_number(e.stats.t1), csv_number(e.stats.t2));
  return out;
}

std::string events_csv(const Results& r) {
  std::string out = "sea_state,speed_ms,heading_deg,point,event,level_m,probability,per_hour\n";
  for (const auto& e : r.statistics.events)
    out += fmt::format("{},{},{},{},{},{},{},{}\n", r.spectra[e.sea_state].spec.name, csv_number(e.speed_ms),
                       csv_number(rad_to_deg(e.heading_rad)), e.point, e.event, csv_number(e.level),
                       csv_number(e.stats.probability), csv_number(e.stats.per_hour));
  return out;
}

}  // namespace seastrip::report
