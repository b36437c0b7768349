// deck/keywords.cpp — every deck keyword, declared once: syntax, units, default, doc, handler.
#include "deck/keywords.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "deck/card_reader.hpp"
#include "deck/hull_import.hpp"
#include "deck/parse.hpp"

namespace seastrip::deck {

namespace {

// ---- helpers shared by the handlers -------------------------------------------------------

int width(const Token& t) { return static_cast<int>(std::max<std::size_t>(1, t.text.size())); }

void error_at(ParseContext& c, const Token& t, const std::string& msg) {
  c.diag.error(t.loc, msg, c.cards.text_of(t), width(t));
}

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

/// Check the number of values; `what` lists them with units, e.g. "L_pp [m]".
bool expect_count(ParseContext& c, const Card& card, std::size_t n, std::string_view what) {
  if (card.values.size() == n) return true;
  if (card.values.size() < n) {
    c.diag.error(card.keyword.loc,
                 fmt::format("{} expects {} value{} ({}); got {}", card.name, n, n == 1 ? "" : "s",
                             what, card.values.size()),
                 c.cards.text_of(card.keyword), width(card.keyword));
  } else {
    const Token& extra = card.values[n];
    error_at(c, extra,
             fmt::format("{} expects {} value{} ({}); got {}: unexpected \"{}\"", card.name, n,
                         n == 1 ? "" : "s", what, card.values.size(), extra.text));
  }
  return false;
}

bool number(ParseContext& c, const Card& card, const Token& t, std::string_view what, double& v) {
  if (parse_number(t.text, v)) return true;
  error_at(c, t, fmt::format("{}: {} must be a number; found \"{}\"", card.name, what, t.text));
  return false;
}

/// A number with lo < v (strict) or lo <= v, and v <= hi.
bool number_in(ParseContext& c, const Card& card, const Token& t, std::string_view what,
               std::string_view unit, double lo, bool strict_lo, double hi, double& v) {
  if (!number(c, card, t, what, v)) return false;
  const bool ok_lo = strict_lo ? v > lo : v >= lo;
  if (ok_lo && v <= hi) return true;
  std::string range;
  if (hi == std::numeric_limits<double>::infinity())
    range = fmt::format("{} {} {}", strict_lo ? ">" : ">=", lo, unit);
  else if (strict_lo)
    range = fmt::format("> {} and <= {} {}", lo, hi, unit);
  else
    range = fmt::format("between {} and {} {}", lo, hi, unit);
  error_at(c, t, fmt::format("{}: {} must be {}; found {}", card.name, what, range, t.text));
  return false;
}

constexpr double inf = std::numeric_limits<double>::infinity();

void set_scalar(ParseContext& c, const Card& card, Given<double>& target, std::string_view what,
                std::string_view unit, double lo, bool strict_lo, double hi) {
  if (!expect_count(c, card, 1, fmt::format("{} [{}]", what, unit))) return;
  double v = 0.0;
  if (number_in(c, card, card.values[0], what, unit, lo, strict_lo, hi, v)) {
    target.value = v;
    target.loc = card.values[0].loc;
    target.given = true;
  }
}

bool read_list(ParseContext& c, const Card& card, std::size_t first, std::vector<double>& out,
               std::string_view what, std::string_view unit, double lo, bool strict_lo, double hi) {
  if (card.values.size() <= first) {
    c.diag.error(card.keyword.loc,
                 fmt::format("{} expects at least one value ({} [{}]); got none", card.name, what, unit),
                 c.cards.text_of(card.keyword), width(card.keyword));
    return false;
  }
  bool ok = true;
  for (std::size_t i = first; i < card.values.size(); ++i) {
    double v = 0.0;
    if (number_in(c, card, card.values[i], fmt::format("{} {}", what, i - first + 1), unit, lo,
                  strict_lo, hi, v))
      out.push_back(v);
    else
      ok = false;
  }
  return ok;
}

// ---- handlers -----------------------------------------------------------------------------

void on_title(const Card& card, ParseContext& c) {
  c.deck.title.value = card.rest_of_line;
  c.deck.title.loc = card.keyword.loc;
  c.deck.title.given = true;
}
void on_density(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.rho, "water density rho", "kg/m^3", 500.0, false, 2000.0);
}
void on_gravity(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.g, "acceleration of gravity g", "m/s^2", 1.0, false, 30.0);
}
void on_lpp(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.lpp, "length between perpendiculars L_pp", "m", 0.0, true, inf);
}
void on_breadth(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.breadth, "moulded breadth B", "m", 0.0, true, inf);
}
void on_draught(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.draught, "draught T", "m", 0.0, true, inf);
}
void on_depth(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.depth, "moulded depth D", "m", 0.0, true, inf);
}
void on_kg(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.kg, "height of G above the base line KG", "m", -inf, false, inf);
}
void on_gm(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.gm, "transverse metacentric height GM", "m", -inf, false, inf);
}
void on_lcg(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.lcg, "longitudinal position of G forward of the AP", "m", -inf, false, inf);
}

void on_gyradii(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 3, "k_xx [m], k_yy [m], k_zz [m]")) return;
  std::array<double, 3> k{};
  const char* names[3] = {"roll radius of gyration k_xx", "pitch radius of gyration k_yy",
                          "yaw radius of gyration k_zz"};
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i)
    ok = number_in(c, card, card.values[i], names[i], "m", 0.0, true, inf, k[i]) && ok;
  if (!ok) return;
  c.deck.gyradii = {k, card.values[0].loc, true};
}

void on_mass(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 2, "mass and its unit, t or kg")) return;
  double v = 0.0;
  if (!number_in(c, card, card.values[0], "ship mass", "t or kg", 0.0, true, inf, v)) return;
  const std::string u = lower(card.values[1].text);
  double factor = 0.0;
  if (u == "t" || u == "tonnes" || u == "tonne") factor = 1000.0;
  if (u == "kg") factor = 1.0;
  if (factor == 0.0) {
    error_at(c, card.values[1], fmt::format("MASS: unit must be t or kg; found \"{}\"", card.values[1].text));
    return;
  }
  c.deck.mass = {v * factor, card.values[0].loc, true};
}

void on_station(const Card& card, ParseContext& c) {
  if (card.values.empty()) {
    c.diag.error(card.keyword.loc,
                 "STATION expects x [m] followed by pairs of half-breadth y [m] and height z [m]; got none",
                 c.cards.text_of(card.keyword), width(card.keyword));
    return;
  }
  StationCard st;
  st.loc = card.keyword.loc;
  bool ok = number(c, card, card.values[0], "station position x", st.x);
  const std::size_t n_pair_values = card.values.size() - 1;
  if (n_pair_values < 2) {
    c.diag.error(card.keyword.loc,
                 fmt::format("STATION at x = {}: expects at least one offset pair (half-breadth y [m], "
                             "height z [m]) after x; got {} value{}",
                             card.values[0].text, n_pair_values, n_pair_values == 1 ? "" : "s"),
                 c.cards.text_of(card.keyword), width(card.keyword));
    return;
  }
  if (n_pair_values % 2 != 0) {
    const Token& last = card.values.back();
    error_at(c, last,
             fmt::format("STATION at x = {}: offsets come in pairs (half-breadth y [m], height z [m]); "
                         "got {} values, the last one \"{}\" has no partner",
                         card.values[0].text, n_pair_values, last.text));
    ok = false;
  }
  for (std::size_t i = 1; i + 1 < card.values.size(); i += 2) {
    OffsetPoint p;
    p.loc = card.values[i].loc;
    const bool ok_y = number(c, card, card.values[i], "half-breadth y", p.y);
    const bool ok_z = number(c, card, card.values[i + 1], "height z", p.z);
    if (ok_y && p.y < 0.0) {
      error_at(c, card.values[i],
               fmt::format("STATION at x = {}: half-breadth must be >= 0 m (port side); found {}",
                           card.values[0].text, card.values[i].text));
      ok = false;
    }
    ok = ok && ok_y && ok_z;
    st.points.push_back(p);
  }
  if (ok) c.deck.stations.push_back(std::move(st));
}

void on_speeds(const Card& card, ParseContext& c) {
  if (card.values.empty()) {
    c.diag.error(card.keyword.loc,
                 "SPEEDS expects a unit (KNOTS, MS or FROUDE) followed by at least one speed; got none",
                 c.cards.text_of(card.keyword), width(card.keyword));
    return;
  }
  const std::string u = lower(card.values[0].text);
  double hi = inf;
  if (u == "knots" || u == "kn") {
    c.deck.speed_unit = SpeedUnit::knots;
  } else if (u == "ms" || u == "m/s") {
    c.deck.speed_unit = SpeedUnit::metres_per_second;
  } else if (u == "froude" || u == "fn") {
    c.deck.speed_unit = SpeedUnit::froude;
    hi = 1.0;
  } else {
    error_at(c, card.values[0],
             fmt::format("SPEEDS: first value must be the unit KNOTS, MS or FROUDE; found \"{}\"",
                         card.values[0].text));
    return;
  }
  std::vector<double> v;
  if (read_list(c, card, 1, v, "speed", u == "froude" || u == "fn" ? "-" : card.values[0].text, 0.0,
                false, hi))
    c.deck.speeds = {v, card.values[0].loc, true};
}

void on_headings(const Card& card, ParseContext& c) {
  std::vector<double> v;
  if (read_list(c, card, 0, v, "heading", "deg", -360.0, false, 360.0))
    c.deck.headings_deg = {v, card.values[0].loc, true};
}

bool frequency_card_once(const Card& card, ParseContext& c) {
  // OMEGA, OMEGA_RANGE and LAMBDA_L all define the wave frequencies: only one may be given.
  for (const char* other : {"OMEGA", "OMEGA_RANGE", "LAMBDA_L"}) {
    if (card.name == other) continue;
    auto it = c.first_seen.find(other);
    if (it != c.first_seen.end()) {
      c.diag.error(card.keyword.loc,
                   fmt::format("{} and {} both define the wave frequencies; give only one", card.name,
                               other),
                   c.cards.text_of(card.keyword), width(card.keyword));
      c.diag.note(it->second, fmt::format("{} was given here", other));
      return false;
    }
  }
  return true;
}

void on_omega(const Card& card, ParseContext& c) {
  if (!frequency_card_once(card, c)) return;
  std::vector<double> v;
  if (read_list(c, card, 0, v, "wave frequency omega", "rad/s", 0.0, true, 100.0)) {
    c.deck.frequencies = {v, card.values[0].loc, true};
    c.deck.frequency_kind = FrequencyKind::omega;
  }
}

void on_omega_range(const Card& card, ParseContext& c) {
  if (!frequency_card_once(card, c)) return;
  if (!expect_count(c, card, 3, "first omega [rad/s], last omega [rad/s], step [rad/s]")) return;
  double a = 0.0, b = 0.0, s = 0.0;
  bool ok = number_in(c, card, card.values[0], "first frequency", "rad/s", 0.0, true, 100.0, a);
  ok = number_in(c, card, card.values[1], "last frequency", "rad/s", 0.0, true, 100.0, b) && ok;
  ok = number_in(c, card, card.values[2], "frequency step", "rad/s", 0.0, true, 100.0, s) && ok;
  if (!ok) return;
  if (b < a) {
    error_at(c, card.values[1], fmt::format("OMEGA_RANGE: last frequency {} rad/s is below the first, {} rad/s",
                                            b, a));
    return;
  }
  const double n = std::floor((b - a) / s + 0.5);
  if (n > 5000) {
    error_at(c, card.values[2], fmt::format("OMEGA_RANGE: step {} rad/s gives {} frequencies; at most 5000",
                                            s, n + 1));
    return;
  }
  std::vector<double> v;
  for (int i = 0; i <= static_cast<int>(n); ++i) v.push_back(a + i * s);
  c.deck.frequencies = {v, card.values[0].loc, true};
  c.deck.frequency_kind = FrequencyKind::omega_range;
}

void on_lambda_l(const Card& card, ParseContext& c) {
  if (!frequency_card_once(card, c)) return;
  std::vector<double> v;
  if (read_list(c, card, 0, v, "wave length ratio lambda/L_pp", "-", 0.0, true, 1000.0)) {
    c.deck.frequencies = {v, card.values[0].loc, true};
    c.deck.frequency_kind = FrequencyKind::wave_length_ratio;
  }
}

void on_water_depth(const Card& card, ParseContext& c) {
  if (card.values.size() == 1 && lower(card.values[0].text) == "deep") {
    c.deck.water_depth = {inf, card.values[0].loc, true};
    return;
  }
  set_scalar(c, card, c.deck.water_depth, "water depth h (or DEEP)", "m", 0.0, true, inf);
}

void on_free_modes(const Card& card, ParseContext& c) {
  if (card.values.empty()) {
    c.diag.error(card.keyword.loc,
                 "FREE_MODES expects at least one mode name (surge, sway, heave, roll, pitch, yaw or ALL); "
                 "got none",
                 c.cards.text_of(card.keyword), width(card.keyword));
    return;
  }
  std::array<bool, 6> free{};
  static constexpr std::array<std::string_view, 6> names{"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (const Token& t : card.values) {
    const std::string w = lower(t.text);
    if (w == "all") {
      free.fill(true);
      continue;
    }
    auto it = std::find(names.begin(), names.end(), w);
    if (it == names.end()) {
      error_at(c, t, fmt::format("FREE_MODES: expected a mode name (surge, sway, heave, roll, pitch, yaw or "
                                 "ALL); found \"{}\"", t.text));
      return;
    }
    free[static_cast<std::size_t>(it - names.begin())] = true;
  }
  c.deck.free_modes = {free, card.values[0].loc, true};
}

// Report parts by chapter; `loads` also switches the ch.8 calculation on.
constexpr std::array<std::string_view, 13> output_words{
    "all",      "echo",       "lewis",   "coefficients_2d",  "viscous", "coefficients", "wave_loads",
    "motions",  "loads",      "added_resistance", "spectra", "statistics", "none"};

std::string output_word_list() {
  std::string list;
  for (auto w : output_words) {
    if (!list.empty()) list += ", ";
    list += w;
  }
  return list;
}

void on_output(const Card& card, ParseContext& c) {
  std::vector<std::string> words;
  for (const Token& t : card.values) {
    const std::string w = lower(t.text);
    if (std::find(output_words.begin(), output_words.end(), w) == output_words.end()) {
      error_at(c, t, fmt::format("OUTPUT: expected one of {}; found \"{}\"", output_word_list(), t.text));
      return;
    }
    words.push_back(w);
  }
  if (words.empty()) {
    c.diag.error(card.keyword.loc, fmt::format("OUTPUT expects at least one report part ({})", output_word_list()),
                 c.cards.text_of(card.keyword), width(card.keyword));
    return;
  }
  c.deck.output_parts = {words, card.keyword.loc, true};
}

// ch.5-7 cards
void on_end_terms(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 1, "ON or OFF")) return;
  const std::string w = lower(card.values[0].text);
  if (w != "on" && w != "off") {
    error_at(c, card.values[0], fmt::format("END_TERMS: expected ON or OFF; found \"{}\"", card.values[0].text));
    return;
  }
  c.deck.end_terms = {w == "on", card.values[0].loc, true};
}

void on_orbital_velocity(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 1, "AREA_MEAN or EQUIVALENT_ELEVATION")) return;
  const std::string w = lower(card.values[0].text);
  OrbitalVelocity v = OrbitalVelocity::area_mean;
  if (w == "equivalent_elevation") {
    v = OrbitalVelocity::equivalent_elevation;
  } else if (w != "area_mean") {
    error_at(c, card.values[0],
             fmt::format("ORBITAL_VELOCITY: expected AREA_MEAN or EQUIVALENT_ELEVATION; found \"{}\"",
                         card.values[0].text));
    return;
  }
  c.deck.orbital_velocity = {v, card.values[0].loc, true};
}

void on_point(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 4, "name, x [m] forward of the AP, y [m] to port, z [m] above the base line")) return;
  PointCard p;
  p.name = card.values[0].text;
  p.loc = card.keyword.loc;
  bool ok = number(c, card, card.values[1], "point x", p.x);
  ok = number(c, card, card.values[2], "point y", p.y) && ok;
  ok = number(c, card, card.values[3], "point z", p.z) && ok;
  if (ok) c.deck.points.push_back(std::move(p));
}

// COURSE_KEEPING <C_R> <B_R>: the yaw autopilot of ch.7 (rudder moment N_R = -(C_R psi + B_R psi_dot)).
void on_course_keeping(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 2, "yaw stiffness C_R [N m/rad], yaw damping B_R [N m s/rad]")) return;
  std::array<double, 2> v{};
  bool ok = number_in(c, card, card.values[0], "yaw stiffness C_R", "N m/rad", 0.0, false, inf, v[0]);
  ok = number_in(c, card, card.values[1], "yaw damping B_R", "N m s/rad", 0.0, false, inf, v[1]) && ok;
  if (!ok) return;
  if (v[0] == 0.0) {
    error_at(c, card.values[0],
             "COURSE_KEEPING: yaw stiffness C_R must be > 0 N m/rad (the autopilot's restoring in yaw; damping "
             "alone leaves yaw without restoring); found 0. Leave the card out for no course keeping");
    return;
  }
  c.deck.course_keeping = {v, card.values[0].loc, true};
}

// ch.4 cards
void on_roll_damping(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 1, "IKEDA, DECAY or NONE")) return;
  const std::string w = lower(card.values[0].text);
  RollDampingChoice v = RollDampingChoice::ikeda;
  if (w == "decay") {
    v = RollDampingChoice::decay;
  } else if (w == "none") {
    v = RollDampingChoice::none;
  } else if (w != "ikeda") {
    error_at(c, card.values[0],
             fmt::format("ROLL_DAMPING: expected IKEDA, DECAY or NONE; found \"{}\"", card.values[0].text));
    return;
  }
  c.deck.roll_damping = {v, card.values[0].loc, true};
}

void on_bilge_keel(const Card& card, ParseContext& c) {
  if (card.values.size() != 2 && card.values.size() != 3) {
    c.diag.error(card.keyword.loc,
                 fmt::format("BILGE_KEEL expects 2 or 3 values (length [m], breadth [m], optional x of the "
                             "keel's middle [m]); got {}",
                             card.values.size()),
                 c.cards.text_of(card.keyword), width(card.keyword));
    return;
  }
  BilgeKeelCard k;
  k.loc = card.keyword.loc;
  bool ok = number_in(c, card, card.values[0], "bilge keel length", "m", 0.0, true, inf, k.length);
  ok = number_in(c, card, card.values[1], "bilge keel breadth", "m", 0.0, true, inf, k.breadth) && ok;
  if (card.values.size() == 3) {
    ok = number(c, card, card.values[2], "x of the bilge keel's middle", k.x_centre) && ok;
    k.x_given = true;
  }
  if (ok) c.deck.bilge_keels.push_back(k);
}

void on_roll_decay(const Card& card, ParseContext& c) {
  const std::size_t n = card.values.size();
  if (n < 5 || (n - 1) % 2 != 0) {
    c.diag.error(card.keyword.loc,
                 fmt::format("ROLL_DECAY expects the speed [m/s] and at least two pairs (mean amplitude "
                             "[deg], extinction coefficient kappa [-]); got {} value{}",
                             n, n == 1 ? "" : "s"),
                 c.cards.text_of(card.keyword), width(card.keyword));
    return;
  }
  RollDecayCard d;
  d.loc = card.keyword.loc;
  bool ok = number_in(c, card, card.values[0], "speed of the decay test", "m/s", 0.0, false, inf, d.speed_ms);
  for (std::size_t i = 1; i + 1 < n; i += 2) {
    double amp = 0.0, kappa = 0.0;
    ok = number_in(c, card, card.values[i], "mean roll amplitude", "deg", 0.0, true, 60.0, amp) && ok;
    ok = number_in(c, card, card.values[i + 1], "extinction coefficient kappa", "-", 0.0, false, 1.0, kappa) &&
         ok;
    d.points.emplace_back(amp, kappa);
  }
  if (ok) c.deck.roll_decays.push_back(std::move(d));
}

void on_surge_method(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 1, "SARGENT_KAPLAN or LONGITUDINAL_LEWIS")) return;
  const std::string w = lower(card.values[0].text);
  if (w != "sargent_kaplan" && w != "longitudinal_lewis") {
    error_at(c, card.values[0], fmt::format("SURGE_METHOD: expected SARGENT_KAPLAN or LONGITUDINAL_LEWIS; found \"{}\"",
                                            card.values[0].text));
    return;
  }
  c.deck.surge_longitudinal_lewis = {w == "longitudinal_lewis", card.values[0].loc, true};
}

void on_section_method(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 1, "LEWIS or CLOSE_FIT")) return;
  const std::string w = lower(card.values[0].text);
  if (w != "lewis" && w != "close_fit") {
    error_at(c, card.values[0], fmt::format("SECTION_METHOD: expected LEWIS or CLOSE_FIT; found \"{}\"",
                                            card.values[0].text));
    return;
  }
  c.deck.section_close_fit = {w == "close_fit", card.values[0].loc, true};
}

void on_wave_amplitude(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.wave_amplitude, "regular wave amplitude zeta_a", "m", 0.0, true, inf);
}

void on_roll_amplitude(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.roll_amplitude_deg, "roll amplitude for the linearisation", "deg", 0.0, true, 60.0);
}

void on_resistance(const Card& card, ParseContext& c) {
  if (!card.values.empty() && lower(card.values[0].text) == "ittc57") {
    if (card.values.size() > 2) {
      error_at(c, card.values[2], "RESISTANCE ITTC57 expects at most one value (form factor k [-])");
      return;
    }
    double k = -1.0;
    if (card.values.size() == 2 &&
        !number_in(c, card, card.values[1], "form factor k", "-", 0.0, false, 2.0, k))
      return;
    c.deck.form_factor = {k, card.values[0].loc, true};
    return;
  }
  const std::size_t n = card.values.size();
  if (n < 4 || n % 2 != 0) {
    c.diag.error(card.keyword.loc,
                 fmt::format("RESISTANCE expects ITTC57 [k] or at least two pairs (speed [m/s], "
                             "resistance [kN]); got {} value{}",
                             n, n == 1 ? "" : "s"),
                 c.cards.text_of(card.keyword), width(card.keyword));
    return;
  }
  std::vector<double> v;
  bool ok = true;
  double last_speed = -1.0;
  for (std::size_t i = 0; i + 1 < n; i += 2) {
    double speed = 0.0, r = 0.0;
    const bool ok_v = number_in(c, card, card.values[i], "speed", "m/s", 0.0, false, inf, speed);
    ok = number_in(c, card, card.values[i + 1], "resistance", "kN", 0.0, false, inf, r) && ok && ok_v;
    if (ok_v && speed <= last_speed) {
      error_at(c, card.values[i], fmt::format("RESISTANCE: speeds must increase; {} m/s follows {} m/s",
                                              card.values[i].text, last_speed));
      ok = false;
    }
    last_speed = speed;
    v.push_back(speed);
    v.push_back(r * 1000.0);  // kN -> N
  }
  if (ok) c.deck.resistance = {v, card.values[0].loc, true};
}

// ch.10-11 cards
bool spectrum_number(ParseContext& c, const Card& card, std::size_t i, std::string_view what, std::string_view unit,
                     double hi, double& v) {
  if (i >= card.values.size()) {
    c.diag.error(card.keyword.loc, fmt::format("SPECTRUM {}: missing {} [{}]", card.values[0].text, what, unit),
                 c.cards.text_of(card.keyword), width(card.keyword));
    return false;
  }
  return number_in(c, card, card.values[i], what, unit, 0.0, true, hi, v);
}

void on_spectrum(const Card& card, ParseContext& c) {
  constexpr std::string_view forms =
      "<name> NEUMANN <H1/3> [T1|T2|TP] <T>, <name> BRETSCHNEIDER <H1/3> <T1|T2|TP> <T>, "
      "<name> JONSWAP <H1/3> <Tp> [gamma] or <name> TABLE <w1> <S1> <w2> <S2> ...";
  double dummy = 0.0;
  if (card.values.size() < 2 || parse_number(card.values[0].text, dummy)) {
    c.diag.error(card.keyword.loc, fmt::format("SPECTRUM expects {}", forms), c.cards.text_of(card.keyword),
                 width(card.keyword));
    return;
  }
  SpectrumCard s;
  s.name = card.values[0].text;
  s.loc = card.keyword.loc;
  for (const auto& other : c.deck.spectra)
    if (lower(other.name) == lower(s.name)) {
      error_at(c, card.values[0], fmt::format("SPECTRUM: sea state \"{}\" is defined twice", s.name));
      c.diag.note(other.loc, fmt::format("\"{}\" was first defined here", other.name));
      return;
    }
  const std::string type = lower(card.values[1].text);
  auto period_word = [&](std::size_t i, SpectrumPeriod& k) {
    if (i >= card.values.size()) return false;
    const std::string w = lower(card.values[i].text);
    if (w == "t1") k = SpectrumPeriod::t1;
    else if (w == "t2") k = SpectrumPeriod::t2;
    else if (w == "tp") k = SpectrumPeriod::tp;
    else return false;
    return true;
  };
  bool ok = true;
  std::size_t used = 0;
  if (type == "neumann" || type == "bretschneider") {
    s.type = type == "neumann" ? SpectrumType::neumann : SpectrumType::bretschneider;
    ok = spectrum_number(c, card, 2, "significant wave height H1/3", "m", 30.0, s.h13);
    std::size_t i = 3;
    if (period_word(3, s.period_kind)) {
      i = 4;
    } else if (s.type == SpectrumType::neumann) {
      s.period_kind = SpectrumPeriod::t2;
    } else {
      if (card.values.size() > 3)
        error_at(c, card.values[3],
                 fmt::format("SPECTRUM {}: BRETSCHNEIDER needs the kind of period, T1, T2 or TP; found \"{}\"",
                             s.name, card.values[3].text));
      else
        c.diag.error(card.keyword.loc, fmt::format("SPECTRUM {}: BRETSCHNEIDER needs T1, T2 or TP and a period", s.name),
                     c.cards.text_of(card.keyword), width(card.keyword));
      return;
    }
    ok = spectrum_number(c, card, i, "period", "s", 40.0, s.period) && ok;
    used = i + 1;
  } else if (type == "jonswap") {
    s.type = SpectrumType::jonswap;
    s.period_kind = SpectrumPeriod::tp;
    ok = spectrum_number(c, card, 2, "significant wave height H1/3", "m", 30.0, s.h13);
    ok = spectrum_number(c, card, 3, "peak period Tp", "s", 40.0, s.period) && ok;
    used = 4;
    if (card.values.size() > 4) {
      ok = number_in(c, card, card.values[4], "peak enhancement factor gamma", "-", 1.0, false, 20.0, s.gamma) && ok;
      used = 5;
    }
  } else if (type == "table") {
    s.type = SpectrumType::table;
    const std::size_t n = card.values.size() - 2;
    if (n < 4 || n % 2 != 0) {
      c.diag.error(card.keyword.loc,
                   fmt::format("SPECTRUM {}: TABLE expects pairs of omega [rad/s] and S [m^2 s/rad], at least two; "
                               "got {} value{}",
                               s.name, n, n == 1 ? "" : "s"),
                   c.cards.text_of(card.keyword), width(card.keyword));
      return;
    }
    for (std::size_t i = 2; i + 1 < card.values.size(); i += 2) {
      double om = 0.0, sd = 0.0;
      const bool a = number_in(c, card, card.values[i], "table frequency", "rad/s", 0.0, true, 100.0, om);
      const bool b = number_in(c, card, card.values[i + 1], "table density", "m^2 s/rad", 0.0, false, inf, sd);
      if (a && !s.table_omegas.empty() && om <= s.table_omegas.back()) {
        error_at(c, card.values[i], fmt::format("SPECTRUM {}: table frequencies must increase; {} follows {}", s.name,
                                                card.values[i].text, s.table_omegas.back()));
        ok = false;
      }
      ok = ok && a && b;
      s.table_omegas.push_back(om);
      s.table_density.push_back(sd);
    }
    used = card.values.size();
  } else {
    error_at(c, card.values[1], fmt::format("SPECTRUM {}: type must be NEUMANN, BRETSCHNEIDER, JONSWAP or TABLE; "
                                            "found \"{}\"",
                                            s.name, card.values[1].text));
    return;
  }
  if (ok && used < card.values.size()) {
    error_at(c, card.values[used], fmt::format("SPECTRUM {}: unexpected \"{}\" (forms: {})", s.name,
                                               card.values[used].text, forms));
    ok = false;
  }
  if (ok) c.deck.spectra.push_back(std::move(s));
}

void on_spreading(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.spreading_n, "spreading exponent n of cos^n", "-", 0.0, false, 100.0);
}

void on_swell_up(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 2, "static coefficient C_static [-], dynamic factor C_dynamic [-]")) return;
  std::array<double, 2> v{};
  bool ok = number_in(c, card, card.values[0], "static swell-up coefficient C_static", "-", 0.0, false, 10.0, v[0]);
  ok = number_in(c, card, card.values[1], "dynamic swell-up factor C_dynamic", "-", 0.5, false, 3.0, v[1]) && ok;
  if (ok) c.deck.swell_up = {v, card.values[0].loc, true};
}

void on_slam_velocity(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 1, "SUBSTANTIAL or LOCAL")) return;
  const std::string w = lower(card.values[0].text);
  if (w != "substantial" && w != "local") {
    error_at(c, card.values[0],
             fmt::format("SLAM_VELOCITY: expected SUBSTANTIAL or LOCAL; found \"{}\"", card.values[0].text));
    return;
  }
  c.deck.slam_speed_term = {w == "substantial", card.values[0].loc, true};
}

void on_slam_threshold(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.slam_threshold, "slamming velocity coefficient v_cr/sqrt(g L_pp)", "-", 0.0, false, 1.0);
}

// ch.8 cards
void on_mass_distribution(const Card& card, ParseContext& c) {
  if (!expect_count(c, card, 6,
                    "x_aft [m], x_fore [m], mass [t], x_g [m] forward of the AP, z_g [m] above base, k_xx [m]"))
    return;
  MassDistributionCard m;
  m.loc = card.keyword.loc;
  double t = 0.0;
  bool ok = number(c, card, card.values[0], "aft end x_aft", m.x_aft);
  ok = number(c, card, card.values[1], "forward end x_fore", m.x_fore) && ok;
  ok = number_in(c, card, card.values[2], "mass of the interval", "t", 0.0, false, inf, t) && ok;
  ok = number(c, card, card.values[3], "centre of gravity x_g", m.xg) && ok;
  ok = number(c, card, card.values[4], "centre of gravity z_g", m.zg) && ok;
  ok = number_in(c, card, card.values[5], "roll radius of gyration k_xx", "m", 0.0, false, inf, m.kxx) && ok;
  if (!ok) return;
  if (m.x_fore <= m.x_aft) {
    error_at(c, card.values[1], fmt::format("MASS_DISTRIBUTION: x_fore = {} m must be forward of x_aft = {} m",
                                            m.x_fore, m.x_aft));
    return;
  }
  // The mass per metre is linear over the interval; it stays >= 0 for x_g within 1/6 of the length
  // of the interval's middle.
  const double l = m.x_fore - m.x_aft, mid = 0.5 * (m.x_aft + m.x_fore);
  if (std::abs(m.xg - mid) > l / 6.0 * (1.0 + 1e-9)) {
    error_at(c, card.values[3],
             fmt::format("MASS_DISTRIBUTION: x_g = {} m must lie within l/6 = {:.4g} m of the interval's middle "
                         "{:.4g} m (linear mass per metre >= 0); split the interval",
                         m.xg, l / 6.0, mid));
    return;
  }
  m.mass = t * 1000.0;
  c.deck.mass_distribution.push_back(m);
}

void on_cuts(const Card& card, ParseContext& c) {
  std::vector<double> v;
  if (!read_list(c, card, 0, v, "cut position x", "m", -inf, false, inf)) return;
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  c.deck.cuts = {v, card.values[0].loc, true};
}

void on_torsion_axis(const Card& card, ParseContext& c) {
  set_scalar(c, card, c.deck.torsion_axis, "height of the torsion axis above the base line", "m", -inf, false, inf);
}
// HULL_FILE (hull import, deck/hull_import.hpp)
void on_hull_file(const Card& card, ParseContext& c) {
  if (card.values.size() < 2 || card.values.size() > 3) {
    c.diag.error(card.keyword.loc,
                 fmt::format("HULL_FILE expects a format (XYZ or PDSTRIP), a file name and optionally Z_UP or "
                             "Z_DOWN; got {} value{}",
                             card.values.size(), card.values.size() == 1 ? "" : "s"),
                 c.cards.text_of(card.keyword), width(card.keyword));
    return;
  }
  const std::string f = lower(card.values[0].text);
  if (f != "xyz" && f != "pdstrip") {
    error_at(c, card.values[0], fmt::format("HULL_FILE: format must be XYZ or PDSTRIP; found \"{}\"", card.values[0].text));
    return;
  }
  HullZ z = HullZ::up;
  if (card.values.size() == 3) {
    const std::string zs = lower(card.values[2].text);
    if (zs == "z_down") {
      z = HullZ::down;
    } else if (zs != "z_up") {
      error_at(c, card.values[2], fmt::format("HULL_FILE: third value must be Z_UP or Z_DOWN; found \"{}\"",
                                              card.values[2].text));
      return;
    }
  }
  for (const Card& other : c.cards.cards)
    if (other.name == "STATION") {
      c.diag.error(card.keyword.loc, "HULL_FILE and STATION cards both given; give the hull in one way",
                   c.cards.text_of(card.keyword), width(card.keyword));
      c.diag.note(other.keyword.loc, "the first STATION card is here");
      return;
    }
  namespace fs = std::filesystem;
  fs::path p = card.values[1].text;
  if (p.is_relative()) p = fs::path(card.keyword.loc.file).parent_path() / p;
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    error_at(c, card.values[1], fmt::format("HULL_FILE: cannot open \"{}\": {}", p.string(), std::strerror(errno)));
    return;
  }
  std::ostringstream text;
  text << in.rdbuf();
  auto stations = import_hull(p.string(), text.str(), f == "xyz" ? HullFormat::xyz : HullFormat::pdstrip, z, c.diag);
  for (auto& st : stations) c.deck.stations.push_back(std::move(st));
}

// clang-format off
constexpr std::array<KeywordSpec, 43> table{{
  {"TITLE", "TITLE <text>", "-", "(empty)", "all",
   "Title of the run, printed in the banner of every report page.", false, on_title},
  {"DENSITY", "DENSITY <rho>", "kg/m^3", "1025", "ch.2",
   "Density of the water (1000 for fresh water, 1025 for sea water).", false, on_density},
  {"GRAVITY", "GRAVITY <g>", "m/s^2", "9.81", "ch.2",
   "Acceleration of gravity.", false, on_gravity},
  {"LPP", "LPP <L>", "m", "required", "ch.2",
   "Length between perpendiculars. x = 0 is the aft perpendicular (AP), x = L_pp the forward one (FP).",
   false, on_lpp},
  {"BREADTH", "BREADTH <B>", "m", "required", "ch.2",
   "Moulded breadth (used for coefficients of form; the offsets define the hull).", false, on_breadth},
  {"DRAUGHT", "DRAUGHT <T>", "m", "required", "ch.2",
   "Draught above the base line, even keel: the still-water line is z = T at every station.", false, on_draught},
  {"DEPTH", "DEPTH <D>", "m", "none", "ch.2",
   "Moulded depth; when given, no offset may lie above it.", false, on_depth},
  {"STATION", "STATION <x> <y1> <z1> <y2> <z2> ...", "m", "at least 3 required", "ch.2",
   "One hull section: its position x forward of the AP, then offset pairs (half-breadth y on the port side, "
   "height z above the base line) from the keel upwards, to the waterline or to the deck. Continuation lines "
   "(starting with a number) may carry more pairs. The contour is closed to the centre line horizontally "
   "at the first point. Stations must be given in increasing x.", true, on_station},
  {"KG", "KG <KG>", "m", "required (or GM)", "ch.2",
   "Height of the centre of gravity G above the base line.", false, on_kg},
  {"GM", "GM <GM>", "m", "alternative to KG", "ch.2",
   "Transverse metacentric height, uncorrected; KG = KM_T - GM.", false, on_gm},
  {"LCG", "LCG <x_G>", "m", "LCB", "ch.2",
   "Longitudinal position of G forward of the AP. The ship floats at even keel, so it must agree with the "
   "computed LCB (a warning is given when it differs by more than 0.5 % of L_pp).", false, on_lcg},
  {"GYRADII", "GYRADII <k_xx> <k_yy> <k_zz>", "m", "0.35 B, 0.25 L_pp, 0.25 L_pp", "ch.2",
   "Radii of gyration of the ship's mass about the roll, pitch and yaw axes through G.", false, on_gyradii},
  {"MASS", "MASS <m> <t|kg>", "t or kg", "rho * displaced volume", "ch.2",
   "Mass of the ship; a warning is given when it differs from rho * volume by more than 0.5 %. The "
   "equations of motion use rho * volume (the floating condition).", false, on_mass},
  {"SPEEDS", "SPEEDS <KNOTS|MS|FROUDE> <V1> <V2> ...", "kn, m/s or -", "0", "ch.5",
   "Forward speeds of the ship, in knots, in m/s, or as Froude numbers V/sqrt(g L_pp).", false, on_speeds},
  {"HEADINGS", "HEADINGS <mu1> <mu2> ...", "deg", "180", "ch.6",
   "Wave headings mu relative to the ship's course: 180 = head seas, 90 = beam seas from starboard, "
   "0 = following seas.", false, on_headings},
  {"OMEGA", "OMEGA <w1> <w2> ...", "rad/s", "0.2 to 2.0 step 0.1 (scaled)", "ch.6",
   "Circular wave frequencies. Exactly one of OMEGA, OMEGA_RANGE and LAMBDA_L may be given.", false, on_omega},
  {"OMEGA_RANGE", "OMEGA_RANGE <from> <to> <step>", "rad/s", "-", "ch.6",
   "Wave frequencies from, from+step, ... to (inclusive).", false, on_omega_range},
  {"LAMBDA_L", "LAMBDA_L <r1> <r2> ...", "-", "-", "ch.6",
   "Wave lengths as ratios lambda/L_pp (converted with the dispersion relation of the water depth).",
   false, on_lambda_l},
  {"WATER_DEPTH", "WATER_DEPTH <h|DEEP>", "m", "DEEP", "ch.6",
   "Water depth for the wave potential (dispersion omega^2 = g k tanh k h). The 2-D coefficients stay "
   "deep-water, so the keel clearance should be at least 40-50 % of the draught.", false, on_water_depth},
  {"FREE_MODES", "FREE_MODES <mode> ...", "-", "ALL", "ch.7",
   "Modes free to move (surge, sway, heave, roll, pitch, yaw, ALL); the others are restrained (held at zero), "
   "as in model tests free in heave and pitch only.", false, on_free_modes},
  {"OUTPUT", "OUTPUT <part> ...", "-", "all parts but coefficients_2d", "report",
   "Report parts to print, one per report chapter: echo (0), lewis (3), coefficients_2d (3, large), viscous (4), "
   "coefficients (5), wave_loads (6), motions (7), loads (8), added_resistance (9), spectra (10), statistics (11); "
   "all for every part, none for hydrostatics only. Without the card every part but coefficients_2d is printed. "
   "Hydrostatics (2) are always printed and every CSV file is always written. loads also switches the ch.8 "
   "calculation on (shear forces, bending and torsional moments; loads.csv, still_water_loads.csv).",
   false, on_output},
  {"HULL_FILE", "HULL_FILE <XYZ|PDSTRIP> <file> [Z_UP|Z_DOWN]", "m", "none (STATION cards)", "ch.2",
   "The hull offsets from a file instead of STATION cards (relative to the deck's folder). XYZ: one point "
   "\"x y z\" per line (x forward of the AP, y half-breadth on the port side or on both sides: |y| is taken, "
   "z above the base line), points of equal x form a station. PDSTRIP: a first line \"<n_sections> <T|F>\" "
   "(number of sections, symmetry flag), then per section \"<x> <n>\" and n pairs \"y z\". Z_UP (default): z "
   "above the base line; Z_DOWN: z positive downward, the deepest point of the file is put on the base line. "
   "Points are sorted from the keel upward, stations by x; errors point at the hull file's line and column. "
   "Not together with STATION cards.", false, on_hull_file},
  {"INCLUDE", "INCLUDE <file>", "-", "-", "all",
   "Read the cards of another file here (relative to the including file).", true, nullptr},
  // ch.4 onwards.
  {"ROLL_DAMPING", "ROLL_DAMPING <IKEDA|DECAY|NONE>", "-", "IKEDA", "ch.4",
   "Viscous roll damping added to the potential damping: IKEDA = Ikeda-Himeno-Tanaka components (friction, "
   "eddy making, hull lift, bilge keels); DECAY = from free-rolling (ROLL_DECAY) extinction coefficients; "
   "NONE = potential damping only. Equivalent linear at the amplitude of ROLL_AMPLITUDE.", false, on_roll_damping},
  {"BILGE_KEEL", "BILGE_KEEL <length> <breadth> [<x_mid>]", "m", "none; x_mid: the middle of the largest sections (of the parallel middle body when several are equal)", "ch.4",
   "A pair of bilge keels (port and starboard): length of ONE keel, breadth (height normal to the hull), and "
   "the x of the keel's middle forward of the AP. The keel sits at the bilge, at the 45-degree point of the "
   "bilge circle of each section (radius estimated from the offsets, see manual/ch04_viscous_damping.md); "
   "it must lie between the first and last station.", true, on_bilge_keel},
  {"ROLL_DECAY", "ROLL_DECAY <V> <phi1> <kappa1> <phi2> <kappa2> ...", "m/s, deg, -", "none", "ch.4",
   "Free-rolling test at speed V: pairs of mean amplitude phi (deg) and extinction coefficient kappa "
   "(non-dimensional damping, = log decrement per half cycle / pi), fitted by kappa = kappa1 + kappa2 phi. "
   "Two pairs give the report's a + b phi form exactly. Used when ROLL_DAMPING DECAY; other speeds are "
   "interpolated linearly (constant outside).", true, on_roll_decay},
  {"ROLL_AMPLITUDE", "ROLL_AMPLITUDE <phi_a>", "deg", "5", "ch.4",
   "Roll amplitude at which the amplitude-dependent roll damping is linearised when no WAVE_AMPLITUDE is "
   "given (and the start value of the iteration when one is).", false, on_roll_amplitude},
  {"WAVE_AMPLITUDE", "WAVE_AMPLITUDE <zeta_a>", "m", "none (fixed ROLL_AMPLITUDE)", "ch.4/7",
   "Regular-wave amplitude for the equivalent linearisation of the roll damping: at every speed, heading and "
   "frequency the viscous roll damping is iterated until the roll amplitude it was linearised at equals "
   "zeta_a times the computed roll transfer function. Without it, the damping is evaluated at ROLL_AMPLITUDE.",
   false, on_wave_amplitude},
  {"RESISTANCE", "RESISTANCE <V1> <R1> <V2> <R2> ... | ITTC57 [<k>]", "m/s, kN", "ITTC57", "ch.4",
   "Still-water resistance curve for the viscous surge damping N11 = dR/dV: pairs of speed (m/s, increasing) "
   "and total resistance (kN); R(0) = 0 is added. ITTC57: R = 1/2 rho S V^2 (1 + k) C_F with the ITTC-1957 "
   "line and S from the section girths; k defaults to the empirical estimate of the manual.", false, on_resistance},
  {"SURGE_METHOD", "SURGE_METHOD <SARGENT_KAPLAN|LONGITUDINAL_LEWIS>", "-", "SARGENT_KAPLAN", "ch.3",
   "Surge 2-D terms: Sargent & Kaplan's total added mass (prolate spheroid) with Kaplan & Jacobs' thin-ship "
   "damping, or the report's alternative, the longitudinal profile (L_pp x T, area coefficient C_B) as a swaying "
   "Lewis section; both distributed along the length by |dA_s/dx|.", false, on_surge_method},
  {"END_TERMS", "END_TERMS <ON|OFF>", "-", "ON", "ch.5",
   "Keep (ON) or drop (OFF) the end terms [g M']_A^F of the strip integrals of d/dx terms (speed terms at a "
   "transom). Without a transom (M' = 0 at both ends) the choice makes no difference. ON treats an end station "
   "with breadth as a dry transom; a warning names an end station that is not a plausible one (clipped Lewis "
   "form, or keel deeper than 3 x the transom immersion): use OFF where the offsets stop before the hull ends "
   "(manual ch05).", false, on_end_terms},
  {"ORBITAL_VELOCITY", "ORBITAL_VELOCITY <AREA_MEAN|EQUIVALENT_ELEVATION>", "-", "AREA_MEAN", "ch.6",
   "Equivalent orbital motion for the diffraction part of the wave loads: AREA_MEAN = mean orbital "
   "acceleration over the sectional area; EQUIVALENT_ELEVATION = vertical zeta* = Z_FK'/(2 rho g y_w) "
   "(Smith effect form). Horizontal components use the area mean in both.", false, on_orbital_velocity},
  {"POINT", "POINT <name> <x> <y> <z>", "m", "none", "ch.7",
   "Point of interest on the ship: x forward of the AP, y to port, z above the base line. Its motions, "
   "accelerations (with the gravity component) and vertical relative motion are reported.", true, on_point},
  {"COURSE_KEEPING", "COURSE_KEEPING <C_R> <B_R>", "N m/rad, N m s/rad", "none (yaw free of restoring)", "ch.7",
   "Course keeping by an autopilot: a rudder yaw moment N_R = -(C_R psi + B_R dpsi/dt) added to the yaw "
   "equation at forward speed (C_66 += C_R, B_66 += B_R; not at zero speed). For a PD autopilot "
   "delta = -K_p psi - K_d dpsi/dt [rad, rad s] with a rudder moment N_delta [N m/rad]: C_R = N_delta K_p, "
   "B_R = N_delta K_d. A pure couple at the stern (ch.8 lateral bending). C_R > 0, B_R >= 0. The report "
   "prints the yaw period 2 pi sqrt(I_zz/C_R) and damping ratio B_R/(2 sqrt(I_zz C_R)) of the rigid ship "
   "(added inertia not included). See manual/ch07_transfer_functions.md.", false, on_course_keeping},
  {"MASS_DISTRIBUTION", "MASS_DISTRIBUTION <x_aft> <x_fore> <mass> <x_g> <z_g> <k_xx>", "m, m, t, m, m, m",
   "rho A_s (c0 + c1 x + c2 x^2) at the height of G, own k_xx = GYRADII k_xx", "ch.8",
   "Mass of one length interval (x from the AP, z_g above the base line, k_xx about its own centre of gravity); "
   "repeatable, intervals may overlap. The mass per metre is linear over the interval with its centre at x_g "
   "(within 1/6 of the length of the middle). The sum must equal rho * volume within 0.5 %, its LCG the LCG "
   "within 0.5 % L_pp and its KG the KG within 2 % T (error beyond, warning and a linear correction within). "
   "Default: the buoyancy curve times a quadratic in x that gives the mass, LCG and k_yy of the loading. "
   "Also switches the loads on.",
   true, on_mass_distribution},
  {"CUTS", "CUTS <x1> <x2> ...", "m", "station midpoints", "ch.8",
   "Positions (forward of the AP) of the cuts where the shear forces, bending and torsional moments are "
   "computed (loads.csv). Also switches the loads on.",
   false, on_cuts},
  {"TORSION_AXIS", "TORSION_AXIS <z>", "m", "the still-water line (z = T)", "ch.8",
   "Height above the base line of the longitudinal axis about which the torsional moment is taken "
   "(e.g. the shear centre). Also switches the loads on.",
   false, on_torsion_axis},
  {"SPECTRUM", "SPECTRUM <name> <NEUMANN|BRETSCHNEIDER|JONSWAP|TABLE> ...", "m, s, rad/s", "none", "ch.10",
   "One sea state (irregular waves): NEUMANN <H1/3> [T1|T2|TP] <T> (period T2 when no kind is given), "
   "BRETSCHNEIDER <H1/3> <T1|T2|TP> <T>, JONSWAP <H1/3> <Tp> [gamma] (mean JONSWAP gamma = 3.3), or "
   "TABLE <w1> <S1> <w2> <S2> ... (S_zeta in m^2 s/rad at increasing omega, linear between, zero outside). "
   "Parametric forms are normalised so that 4 sqrt(m0) = H1/3; the report prints H1/3, Tp, T1, T2 from "
   "each spectrum's own moments. The name (not a number) labels the sea state in the report and CSV files; "
   "statistics are computed for every sea state, speed and heading.", true, on_spectrum},
  {"SPREADING", "SPREADING <n>", "-", "0 (long-crested)", "ch.10",
   "Short-crested seas for all sea states: energy spread over wave directions mu + theta, |theta| < 90 deg, "
   "with D(theta) = C_n cos^n(theta), summed over the deck's HEADINGS (each heading takes the directions "
   "nearest to it; port-starboard symmetry folds directions into 0-180 deg).", false, on_spreading},
  {"SWELL_UP", "SWELL_UP <C_static> <C_dynamic>", "-", "0.375 1.0", "ch.11",
   "Bow swell-up for green water at points in the entrance (x >= L_pp - L_E): static swell-up "
   "C_static (B/L_E) V^2/g lowers the freeboard, the relative motion is multiplied by C_dynamic (Tasaki 1963; "
   "constants not recovered from report 815, see manual/ch11_statistics.md).", false, on_swell_up},
  {"SLAM_THRESHOLD", "SLAM_THRESHOLD <c>", "-", "0.093", "ch.11",
   "Ochi's (1964) threshold relative velocity for slamming, v_cr = c sqrt(g L_pp), at POINTs below the "
   "still-water line.", false, on_slam_threshold},
  {"SLAM_VELOCITY", "SLAM_VELOCITY <SUBSTANTIAL|LOCAL>", "-", "SUBSTANTIAL", "ch.11",
   "Relative vertical velocity of Ochi's slamming criterion and of the reported <point>.relative_velocity: "
   "SUBSTANTIAL, the rate of the relative motion following the water past the advancing hull, "
   "i omega_e s_P - V theta (Journee & Adegeest 2003; Journee & Massie 2001); LOCAL, i omega_e s_P (Ochi 1964, "
   "the time derivative at the ship-fixed point). The same at V = 0.", false, on_slam_velocity},
  {"SECTION_METHOD", "SECTION_METHOD <LEWIS|CLOSE_FIT>", "-", "LEWIS", "ch.3",
   "2-D potential coefficients of the sections (sway, heave, roll): LEWIS, the Lewis form of B_s, D_s, "
   "A_s by Ursell-Tasai multipoles; CLOSE_FIT, Frank's (1967) close-fit sources on the wet contour of the "
   "offsets as given, irregular frequencies removed by an interior lid. Used in ch.3, ch.5 and for the "
   "potential (wave) roll damping and inertia of ch.4.", false, on_section_method},
}};
// clang-format on

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::span<const KeywordSpec> keyword_table() { return table; }

const KeywordSpec* find_keyword(std::string_view upper_name) {
  for (const auto& k : table)
    if (k.name == upper_name) return &k;
  return nullptr;
}

std::string suggest_keyword(std::string_view upper_name) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& k : table) {
    const std::size_t d = edit_distance(upper_name, k.name);
    if (d < best_d) {
      best_d = d;
      best = std::string(k.name);
    }
  }
  const std::size_t limit = std::max<std::size_t>(1, upper_name.size() / 3);
  if (best_d <= limit) return best;
  // A keyword given in the plural/singular or with a missing underscore.
  for (const auto& k : table) {
    std::string a(upper_name), b(k.name);
    std::erase(a, '_');
    std::erase(b, '_');
    if (a == b || a + "S" == b || a == b + "S") return std::string(k.name);
  }
  return {};
}

std::string deck_reference_markdown() {
  std::string out =
      "# Deck reference\n\n"
      "Generated by `seastrip --deck-reference` from the keyword table in `src/deck/keywords.cpp`; "
      "a test checks that this file is current.\n\n"
      "A deck is a text file of cards. A card is a keyword followed by its values, separated by blanks, "
      "tabs or commas. A line that starts with a number continues the previous card. `#` or `!` starts a "
      "comment. Keywords are case-insensitive. Units are SI except where the table says otherwise "
      "(degrees for headings, knots when asked for).\n\n"
      "Axes: x forward from the aft perpendicular, y to port, z up from the base line (keel). "
      "Offsets are given on the port side, from the keel upwards.\n\n"
      "| keyword | syntax | units | default | chapter | meaning |\n"
      "|---|---|---|---|---|---|\n";
  for (const auto& k : table) {
    std::string doc(k.doc);
    if (k.handler == nullptr && k.name != "INCLUDE") doc = "*Reserved; not yet supported.* " + doc;
    if (k.repeatable) doc += " May be repeated.";
    out += fmt::format("| `{}` | `{}` | {} | {} | {} | {} |\n", k.name, k.syntax, k.units, k.default_text,
                       k.chapter, doc);
  }
  return out;
}

}  // namespace seastrip::deck
