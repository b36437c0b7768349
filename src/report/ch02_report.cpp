// report/ch02_report.cpp — "2. SHIP DEFINITION AND HYDROSTATICS" and its CSV files.
#include <fmt/format.h>

#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";

struct Item {
  const char* key;
  const char* label;
  const char* unit;
  double value;
};

std::vector<Item> hydro_items(const Results& r) {
  const auto& h = r.ship.hydrostatics;
  const auto& s = r.ship;
  const auto& l = s.loading;
  return {
      {"lpp", "Length between perpendiculars L_pp", "m", s.lpp},
      {"breadth", "Moulded breadth B", "m", s.breadth},
      {"draught", "Draught T", "m", s.draught},
      {"water_density", "Water density rho", "kg/m^3", s.rho},
      {"gravity", "Acceleration of gravity g", "m/s^2", s.g},
      {"volume", "Displaced volume", "m^3", h.volume},
      {"displacement", "Displacement mass rho*volume", "kg", h.displacement},
      {"lcb", "LCB forward of AP", "m", h.lcb},
      {"kb", "KB above base line", "m", h.kb},
      {"waterplane_area", "Water plane area A_w", "m^2", h.waterplane_area},
      {"lcf", "LCF forward of AP", "m", h.lcf},
      {"midship_area", "Midship section area A_M", "m^2", h.midship_area},
      {"bm_t", "Transverse metacentric radius BM_T", "m", h.bm_t},
      {"bm_l", "Longitudinal metacentric radius BM_L", "m", h.bm_l},
      {"km_t", "KM_T above base line", "m", h.km_t},
      {"km_l", "KM_L above base line", "m", h.km_l},
      {"kg", "KG above base line", "m", l.kg},
      {"xg", "LCG forward of AP", "m", l.xg},
      {"gm_t", "Transverse metacentric height GM_T", "m", h.gm_t},
      {"gm_l", "Longitudinal metacentric height GM_L", "m", h.gm_l},
      {"cb", "Block coefficient C_B", "-", h.cb},
      {"cp", "Prismatic coefficient C_P", "-", h.cp},
      {"cm", "Midship coefficient C_M", "-", h.cm},
      {"cwp", "Water plane coefficient C_WP", "-", h.cwp},
      {"kxx", "Radius of gyration k_xx (roll)", "m", l.kxx},
      {"kyy", "Radius of gyration k_yy (pitch)", "m", l.kyy},
      {"kzz", "Radius of gyration k_zz (yaw)", "m", l.kzz},
  };
}

}  // namespace

std::string ch02_part(const Results& r) {
  std::string out = "\n" + double_rule + " 2. SHIP DEFINITION AND HYDROSTATICS (report 815, ch.2)\n" + double_rule;
  out += "\n HYDROSTATICS AT EVEN KEEL (integration: quadratic between knuckles on sections, Simpson along x)\n\n";
  for (const auto& it : hydro_items(r)) {
    const double v = it.value;
    const std::string num = (std::abs(v) >= 1e6 || (std::abs(v) < 1e-3 && v != 0.0)) ? expo(v, 14, 6) : fixed(v, 14, 5);
    out += fmt::format("   {:<40} {} {}\n", it.label, num, it.unit);
  }
  const auto& fm = r.ship.loading.free_modes;
  std::string free, held;
  const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i) (fm[static_cast<std::size_t>(i)] ? free : held) += std::string(" ") + names[i];
  out += fmt::format("   {:<40} {}\n", "Free modes", free.empty() ? " none" : free);
  if (!held.empty()) out += fmt::format("   {:<40} {}\n", "Restrained modes (held at zero)", held);

  out += "\n SECTIONS (below the still-water line)\n\n";
  const Table t({{"STATION", "", 8, 0, 'I'},
                 {"X", "m", 12, 4, 'F'},
                 {"BREADTH", "m", 12, 4, 'F'},
                 {"DRAUGHT", "m", 12, 4, 'F'},
                 {"AREA", "m^2", 13, 5, 'F'},
                 {"KB_S", "m", 12, 4, 'F'},
                 {"SIGMA", "-", 10, 4, 'F'},
                 {"H0", "-", 10, 4, 'F'}});
  out += t.header();
  for (const auto& s : r.ship.sections)
    out += t.row({s.number, s.x, s.breadth, s.draught, s.area, s.z_centroid, s.area_coefficient, s.h0});
  return out;
}

void hydrostatics_csv(const Results& r, TextOut& out) {
  out += "quantity,value,unit,description\n";
  for (const auto& it : hydro_items(r))
    out += fmt::format("{},{},{},{}\n", it.key, csv_number(it.value), it.unit, it.label);
}

std::string hydrostatics_csv(const Results& r) {
  return render_text([&](TextOut& o) { hydrostatics_csv(r, o); });
}

}  // namespace seastrip::report
