// ch02_ship/build_ship.cpp — Deck -> Ship and Conditions [R815 ch.2].
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "ch02_ship/ch02_ship.hpp"
#include "core/constants.hpp"
#include "core/dof.hpp"
#include "deck/deck.hpp"

namespace seastrip::ch02 {

Ship build_ship(const deck::Deck& deck, Diagnostics& diag) {
  Ship ship;
  ship.title = deck.title.value;
  ship.rho = deck.rho.value;
  ship.g = deck.g.value;
  ship.lpp = deck.lpp.value;
  ship.breadth = deck.breadth.value;
  ship.draught = deck.draught.value;
  ship.depth = deck.depth.given ? deck.depth.value : 0.0;

  int number = 0;
  for (const auto& st : deck.stations) {
    std::vector<Point2> pts;
    pts.reserve(st.points.size());
    for (const auto& p : st.points) pts.push_back({p.y, p.z});
    Section s = section_geometry(st.x, pts, ship.draught);
    s.number = ++number;
    s.loc = st.loc;
    ship.sections.push_back(std::move(s));
  }

  Loading& ld = ship.loading;
  // KG from the deck, or from GM via KM_T (which does not depend on KG).
  const double kg_for_hydro = deck.kg.given ? deck.kg.value : 0.0;
  ship.hydrostatics = hydrostatics(ship.sections, ship.lpp, ship.breadth, ship.draught, ship.rho, kg_for_hydro);
  Hydrostatics& h = ship.hydrostatics;
  ld.kg = deck.kg.given ? deck.kg.value : h.km_t - deck.gm.value;
  h.gm_t = h.km_t - ld.kg;
  h.gm_l = h.km_l - ld.kg;

  if (h.max_breadth > 0.0 && std::abs(h.max_breadth - ship.breadth) > 0.01 * ship.breadth)
    diag.warning(deck.breadth.loc,
                 fmt::format("BREADTH B = {} m differs by more than 1 % from the largest waterline breadth "
                             "of the offsets, {:.4f} m; the coefficients of form use B",
                             ship.breadth, h.max_breadth));

  ld.mass = h.displacement;  // the floating condition: m = rho nabla [R815 ch.2.5]
  if (deck.mass.given && std::abs(deck.mass.value - ld.mass) > 0.005 * ld.mass)
    diag.warning(deck.mass.loc,
                 fmt::format("MASS = {:.6g} kg differs by {:.2f} % from rho * volume = {:.6g} kg; the ship would "
                             "not float at the given draught. The calculation uses rho * volume",
                             deck.mass.value, 100.0 * (deck.mass.value - ld.mass) / ld.mass, ld.mass));
  ld.xg = deck.lcg.given ? deck.lcg.value : h.lcb;
  if (deck.lcg.given && std::abs(deck.lcg.value - h.lcb) > 0.005 * ship.lpp)
    diag.warning(deck.lcg.loc,
                 fmt::format("LCG = {:.4f} m is {:.4f} m from the LCB ({:.4f} m); at even keel they coincide, "
                             "so the ship would trim. The calculation uses G at the given LCG",
                             deck.lcg.value, deck.lcg.value - h.lcb, h.lcb));
  // Radii of gyration: the deck's, or its declared default (0.35 B, 0.25 L_pp, 0.25 L_pp: deck/keywords.cpp).
  ld.kxx = deck.gyradii.value[0];
  ld.kyy = deck.gyradii.value[1];
  ld.kzz = deck.gyradii.value[2];
  if (!deck.gyradii.given) {
    ld.default_gyradii = true;
    diag.warning(SourceLoc{deck.path, 0, 0},
                 fmt::format("no GYRADII card: using k_xx = 0.35 B = {:.4g} m, k_yy = k_zz = 0.25 L_pp = {:.4g} m",
                             ld.kxx, ld.kyy));
  }
  ld.free_modes = deck.free_modes.value;

  // Rigid-body mass matrix about G, principal axes (I_xz neglected) [R815 ch.2.5].
  auto& M = ld.mass_matrix;
  M.setZero();
  M(idx(Dof::surge), idx(Dof::surge)) = ld.mass;
  M(idx(Dof::sway), idx(Dof::sway)) = ld.mass;
  M(idx(Dof::heave), idx(Dof::heave)) = ld.mass;
  M(idx(Dof::roll), idx(Dof::roll)) = ld.mass * ld.kxx * ld.kxx;
  M(idx(Dof::pitch), idx(Dof::pitch)) = ld.mass * ld.kyy * ld.kyy;
  M(idx(Dof::yaw), idx(Dof::yaw)) = ld.mass * ld.kzz * ld.kzz;

  if (h.gm_t <= 0.0) {
    const SourceLoc at = deck.kg.given ? deck.kg.loc : deck.gm.loc;
    if (ld.free_modes[idx(Dof::roll)])
      diag.warning(at, fmt::format("GM_T = {:.4f} m <= 0 (KG = {:.4f} m, KM_T = {:.4f} m): the ship is unstable in "
                                   "roll; roll has no restoring force and its transfer function is meaningless. "
                                   "Restrain roll (FREE_MODES) as a model test would",
                                   h.gm_t, ld.kg, h.km_t));
    else
      diag.note(at, fmt::format("GM_T = {:.4f} m <= 0: the ship would be unstable in roll; roll is restrained "
                                "(FREE_MODES), so this does not affect the results",
                                h.gm_t));
  }
  return ship;
}

Conditions build_conditions(const deck::Deck& deck, const Ship& ship, Diagnostics& diag) {
  Conditions c;
  c.water_depth = deck.water_depth.value;
  const double g = ship.g;
  const double L = ship.lpp;
  // Speeds [R815 ch.5]: Froude number Fn = V / sqrt(g L_pp).
  const std::vector<double>& v = deck.speeds.value;  // the deck's, or its declared default
  for (double s : v) {
    double ms = s;
    if (deck.speed_unit == deck::SpeedUnit::knots) ms = s * knot;
    if (deck.speed_unit == deck::SpeedUnit::froude) ms = s * std::sqrt(g * L);
    c.speeds.speeds_ms.push_back(ms);
    c.speeds.froude.push_back(ms / std::sqrt(g * L));
    c.speeds.as_given.push_back(s);
  }
  c.speeds.given_unit = deck.speed_unit == deck::SpeedUnit::knots    ? "kn"
                        : deck.speed_unit == deck::SpeedUnit::froude ? "Fn"
                                                                     : "m/s";
  const std::vector<double>& mu = deck.headings_deg.value;
  for (double m : mu) c.headings.headings_rad.push_back(deg_to_rad(m));

  // The deck's frequencies, or the declared OMEGA default (deck/keywords.cpp: 30 evenly spaced in omega
  // from lambda/L_pp = 3 to 0.3).
  std::vector<double> w;
  c.frequencies_defaulted = !deck.frequencies.given;
  if (deck.frequency_kind == deck::FrequencyKind::wave_length_ratio) {
    for (double r : deck.frequencies.value) w.push_back(wave_frequency(2.0 * pi / (r * L), g, c.water_depth));
  } else {
    w = deck.frequencies.value;
  }
  std::sort(w.begin(), w.end());
  const auto last = std::unique(w.begin(), w.end());
  if (last != w.end()) {
    diag.warning(deck.frequencies.loc, "repeated wave frequencies were given; each is computed once");
    w.erase(last, w.end());
  }
  c.frequencies.omegas = w;
  return c;
}

}  // namespace seastrip::ch02
