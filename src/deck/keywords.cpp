// deck/keywords.cpp — every deck keyword, declared once: syntax, units, default, doc, handler.
#include "deck/keywords.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "deck/card_reader.hpp"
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

constexpr std::array<std::string_view, 4> output_words{"all", "echo", "lewis", "coefficients_2d"};

void on_output(const Card& card, ParseContext& c) {
  std::vector<std::string> words;
  for (const Token& t : card.values) {
    const std::string w = lower(t.text);
    if (std::find(output_words.begin(), output_words.end(), w) == output_words.end()) {
      error_at(c, t, fmt::format("OUTPUT: expected one of all, echo, lewis, coefficients_2d; found \"{}\"",
                                 t.text));
      return;
    }
    words.push_back(w);
  }
  if (words.empty()) {
    c.diag.error(card.keyword.loc, "OUTPUT expects at least one report part (all, echo, lewis, coefficients_2d)",
                 c.cards.text_of(card.keyword), width(card.keyword));
    return;
  }
  c.deck.output_parts = {words, card.keyword.loc, true};
}

// clang-format off
constexpr std::array<KeywordSpec, 38> table{{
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
  {"OUTPUT", "OUTPUT <part> ...", "-", "echo lewis", "report",
   "Report parts to print: all, echo, lewis, coefficients_2d (large). Hydrostatics are always printed.",
   false, on_output},
  {"INCLUDE", "INCLUDE <file>", "-", "-", "all",
   "Read the cards of another file here (relative to the including file).", true, nullptr},
  // Reserved for later chapters: accepted names, rejected with a clear message until implemented.
  {"ROLL_DAMPING", "ROLL_DAMPING <method> ...", "-", "-", "ch.4", "Roll damping method (reserved).", false, nullptr},
  {"BILGE_KEEL", "BILGE_KEEL ...", "m", "-", "ch.4", "Bilge keel dimensions (reserved).", true, nullptr},
  {"ROLL_DECAY", "ROLL_DECAY ...", "-", "-", "ch.4", "Free-rolling test coefficients (reserved).", true, nullptr},
  {"ROLL_AMPLITUDE", "ROLL_AMPLITUDE <deg>", "deg", "-", "ch.4", "Roll amplitude for linearisation (reserved).", false, nullptr},
  {"WAVE_AMPLITUDE", "WAVE_AMPLITUDE <m>", "m", "-", "ch.4", "Wave amplitude for roll linearisation (reserved).", false, nullptr},
  {"RESISTANCE", "RESISTANCE ...", "kN", "-", "ch.4", "Still-water resistance curve (reserved).", false, nullptr},
  {"SURGE_METHOD", "SURGE_METHOD ...", "-", "-", "ch.3", "Surge added mass method (reserved).", false, nullptr},
  {"END_TERMS", "END_TERMS <ON|OFF>", "-", "-", "ch.5", "Transom end terms (reserved).", false, nullptr},
  {"ORBITAL_VELOCITY", "ORBITAL_VELOCITY ...", "-", "-", "ch.6", "Equivalent orbital velocity definition (reserved).", false, nullptr},
  {"POINT", "POINT <name> <x> <y> <z>", "m", "-", "ch.7", "Point of interest on the ship (reserved).", true, nullptr},
  {"MASS_DISTRIBUTION", "MASS_DISTRIBUTION ...", "t, m", "-", "ch.8", "Weight per station interval (reserved).", true, nullptr},
  {"CUTS", "CUTS ...", "m", "-", "ch.8", "Positions of the cuts for the loads (reserved).", false, nullptr},
  {"TORSION_AXIS", "TORSION_AXIS <z>", "m", "-", "ch.8", "Reference height for torsion (reserved).", false, nullptr},
  {"SPECTRUM", "SPECTRUM <type> ...", "m, s", "-", "ch.10", "Sea state (reserved).", true, nullptr},
  {"SPREADING", "SPREADING <n>", "-", "-", "ch.10", "Short-crestedness cos^n (reserved).", false, nullptr},
  {"SECTION_METHOD", "SECTION_METHOD <LEWIS|CLOSE_FIT>", "-", "-", "ch.3", "2-D method (reserved).", false, nullptr},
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
