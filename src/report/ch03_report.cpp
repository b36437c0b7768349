// report/ch03_report.cpp — "3. LEWIS COEFFICIENTS" and "3. 2-D POTENTIAL COEFFICIENTS".
#include <fmt/format.h>

#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";
}

std::string ch03_lewis_part(const Results& r) {
  std::string out = "\n" + double_rule + " 3. LEWIS CONFORMAL MAPPING OF THE SECTIONS (report 815, ch.3)\n" +
                    double_rule;
  out += "\n z = M (zeta + a1/zeta + a3/zeta^3); SIGMA_L is the area coefficient mapped (after clipping)\n\n";
  const Table t({{"STATION", "", 8, 0, 'I'},
                 {"X", "m", 12, 4, 'F'},
                 {"H0", "-", 10, 4, 'F'},
                 {"SIGMA", "-", 10, 4, 'F'},
                 {"SIGMA_L", "-", 10, 4, 'F'},
                 {"A1", "-", 10, 5, 'F'},
                 {"A3", "-", 10, 5, 'F'},
                 {"M", "m", 12, 5, 'F'},
                 {"FORM", "", 19, 0, 'S'},
                 {"ADJUSTED", "", 12, 0, 'S'}});
  out += t.header();
  for (std::size_t i = 0; i < r.lewis.size(); ++i) {
    const auto& f = r.lewis[i];
    const auto& s = r.ship.sections[i];
    out += t.row({s.number, s.x, f.h0, f.sigma_input, f.sigma, f.a1, f.a3, f.scale, std::string(name(f.kind)),
                  std::string(f.clip == ch03::LewisClip::none ? "-" : name(f.clip))});
  }
  // SECTION_METHOD CLOSE_FIT: say which sections used which method (nothing for Lewis only, so
  // Lewis reports are unchanged).
  std::string close_fit, lewis;
  for (std::size_t i = 0; i < r.sections_2d.methods.size() && i < r.ship.sections.size(); ++i) {
    std::string& list = r.sections_2d.methods[i] == ch03::SectionMethod::close_fit ? close_fit : lewis;
    list += fmt::format(" {}", r.ship.sections[i].number);
  }
  if (!close_fit.empty()) {
    out +=
        "\n 2-D coefficients (ch.3, ch.4 potential roll damping, ch.5) by Frank's close-fit method on the wet "
        "contour for stations:";
    out += close_fit;
    out += "\n";
    if (!lewis.empty()) {
      out += " by the Lewis form (Ursell-Tasai) for stations (no usable contour):";
      out += lewis;
      out += "\n";
    }
  }
  return out;
}

std::string ch03_coefficients_part(const Results& r) {
  std::string out = "\n" + double_rule +
                    " 3. TWO-DIMENSIONAL POTENTIAL COEFFICIENTS (report 815, ch.3.2-3.4; Ursell-Tasai)\n" + double_rule;
  out += "\n Per unit length; roll and couplings about the waterline point of the section; ship axes.\n";
  const Table t({{"OMEGA", "rad/s", 9, 4, 'F'},
                 {"XI", "-", 9, 4, 'F'},
                 {"M22", "kg/m", 12, 4, 'E'},
                 {"N22", "kg/m/s", 12, 4, 'E'},
                 {"M33", "kg/m", 12, 4, 'E'},
                 {"N33", "kg/m/s", 12, 4, 'E'},
                 {"M44", "kg.m", 12, 4, 'E'},
                 {"N44", "kg.m/s", 12, 4, 'E'},
                 {"M42", "kg", 12, 4, 'E'},
                 {"N42", "kg/s", 12, 4, 'E'}});
  for (std::size_t i = 0; i < r.sections_2d.n_sections(); ++i) {
    const auto& s = r.ship.sections[i];
    // METHOD is printed for close-fit sections only (SECTION_METHOD CLOSE_FIT), so Lewis reports
    // are unchanged.
    const bool close_fit = i < r.sections_2d.methods.size() &&
                           r.sections_2d.methods[i] == ch03::SectionMethod::close_fit;
    out += fmt::format("\n SECTION {}  X = {:.4f} m  FORM {}{}\n", s.number, s.x, name(r.lewis[i].kind),
                       close_fit ? "  METHOD CLOSE_FIT (Frank)" : "");
    out += t.header();
    for (const auto& c : r.sections_2d.values[i])
      out += t.row({c.omega, c.xi, c.sway.added_mass, c.sway.damping, c.heave.added_mass, c.heave.damping,
                    c.roll.added_mass, c.roll.damping, c.sway_roll_added_mass, c.sway_roll_damping});
  }
  return out;
}

void sections_csv(const Results& r, TextOut& out) {
  out += "station,x,breadth,draught,area,area_coefficient,h0,a1,a3,form\n";
  for (std::size_t i = 0; i < r.ship.sections.size(); ++i) {
    const auto& s = r.ship.sections[i];
    const auto& f = r.lewis[i];
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", s.number, csv_number(s.x), csv_number(s.breadth),
                       csv_number(s.draught), csv_number(s.area), csv_number(s.area_coefficient), csv_number(s.h0),
                       csv_number(f.a1), csv_number(f.a3), name(f.kind));
  }
}

std::string sections_csv(const Results& r) {
  return render_text([&](TextOut& o) { sections_csv(r, o); });
}

void section_coefficients_csv(const Results& r, TextOut& out) {
  out += "station,x,omega_e,mode,added_mass,damping,wave_amplitude_ratio\n";
  for (std::size_t i = 0; i < r.sections_2d.n_sections(); ++i) {
    const auto& s = r.ship.sections[i];
    for (const auto& c : r.sections_2d.values[i]) {
      auto row = [&](const char* mode, double m, double n, double w) {
        out += fmt::format("{},{},{},{},{},{},{}\n", s.number, csv_number(s.x), csv_number(c.omega), mode,
                           csv_number(m), csv_number(n), csv_number(w));
      };
      row("sway", c.sway.added_mass, c.sway.damping, c.sway.wave_amplitude_ratio);
      row("heave", c.heave.added_mass, c.heave.damping, c.heave.wave_amplitude_ratio);
      row("roll", c.roll.added_mass, c.roll.damping, c.roll.wave_amplitude_ratio);
      row("sway_roll", c.sway_roll_added_mass, c.sway_roll_damping, 0.0);
      row("roll_sway", c.roll_sway_added_mass, c.roll_sway_damping, 0.0);
    }
  }
}

std::string section_coefficients_csv(const Results& r) {
  return render_text([&](TextOut& o) { section_coefficients_csv(r, o); });
}

}  // namespace seastrip::report
