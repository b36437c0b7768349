// report/ch10_report.cpp — "10. WAVE SPECTRA" and spectra.csv.
#include <fmt/format.h>

#include "core/constants.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";

std::string kind_text(const ch10::SeaStateSpec& s) {
  const char* p = s.period_kind == ch10::PeriodKind::t1 ? "T1" : s.period_kind == ch10::PeriodKind::t2 ? "T2" : "TP";
  switch (s.kind) {
    case ch10::SpectrumKind::neumann: return fmt::format("NEUMANN {}", p);
    case ch10::SpectrumKind::bretschneider: return fmt::format("BRETSCH. {}", p);
    case ch10::SpectrumKind::jonswap: return fmt::format("JONSWAP {:.2f}", s.gamma);
    case ch10::SpectrumKind::table: return "TABLE";
  }
  return "?";
}
}  // namespace

std::string ch10_part(const Results& r) {
  std::string out = "\n" + double_rule + " 10. WAVE SPECTRA (report 815, ch.10)\n" + double_rule;
  out += fmt::format(
      "\n One-sided S_zeta(omega), normalised to 4 sqrt(m0) = H1/3. Parameters below are computed from each\n"
      " spectrum's own moments: composite Simpson on {} points over [0, 10 omega_p] plus the analytic\n"
      " high-frequency tail (relative error of m0 < 1e-7; a TABLE is integrated over its own range).\n"
      " T1 = 2 pi m0/m1, T2 = 2 pi sqrt(m0/m2), TP = 2 pi/omega_peak. {}\n\n",
      ch10::n_quadrature,
      r.spectra.front().spec.spreading_n > 0.0
          ? fmt::format("Short-crested: cos^{:g} spreading over the headings.", r.spectra.front().spec.spreading_n)
          : std::string("Long-crested (no SPREADING card)."));
  const Table p({{"SEA STATE", "", 14, 0, 'S'},
                 {"TYPE GIVEN", "", 16, 0, 'S'},
                 {"GIVEN H1/3", "m", 11, 3, 'F'},
                 {"GIVEN T", "s", 9, 3, 'F'},
                 {"H1/3", "m", 9, 4, 'F'},
                 {"TP", "s", 9, 4, 'F'},
                 {"T1", "s", 9, 4, 'F'},
                 {"T2", "s", 9, 4, 'F'},
                 {"M0", "m^2", 12, 5, 'E'}});
  out += p.header();
  for (const auto& w : r.spectra)
    out += p.row({w.spec.name, kind_text(w.spec), w.spec.h13, w.spec.period, w.h13, w.tp, w.t1, w.t2, w.moments.m0});

  out += "\n SPECTRAL DENSITY ON THE WAVE FREQUENCIES OF THE RUN\n\n";
  for (std::size_t first = 0; first < r.spectra.size(); first += 6) {  // at most 6 sea states per table
    std::vector<Column> cols{{"OMEGA", "rad/s", 9, 4, 'F'}};
    const std::size_t last = std::min(r.spectra.size(), first + 6);
    for (std::size_t s = first; s < last; ++s) cols.push_back({r.spectra[s].spec.name, "m^2 s", 14, 5, 'F'});
    const Table t(cols);
    out += t.header();
    for (std::size_t i = 0; i < r.spectra.front().omegas.size(); ++i) {
      std::string line = fixed(r.spectra.front().omegas[i], 9, 4);
      for (std::size_t s = first; s < last; ++s) line += fixed(r.spectra[s].density[i], 14, 5);
      out += line + "\n";
    }
    out += "\n";
  }
  return out;
}

void spectra_csv(const Results& r, TextOut& out) {
  out += "sea_state,omega,s_zeta\n";
  for (const auto& w : r.spectra)
    for (std::size_t i = 0; i < w.omegas.size(); ++i)
      out += fmt::format("{},{},{}\n", w.spec.name, csv_number(w.omegas[i]), csv_number(w.density[i]));
}

std::string spectra_csv(const Results& r) {
  return render_text([&](TextOut& o) { spectra_csv(r, o); });
}

}  // namespace seastrip::report
