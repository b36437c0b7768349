// pipeline.cpp — one call per Report 815 chapter, in report order; no hidden steps.
#include "pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/dof.hpp"

namespace seastrip {

namespace {
/// ch.4 options from the deck's ROLL_DAMPING, BILGE_KEEL, ROLL_DECAY, ROLL_AMPLITUDE, RESISTANCE.
ch04::Options ch04_options(const deck::Deck& deck, const ch02::Ship& ship) {
  ch04::Options o;
  o.method = deck.roll_damping.value == deck::RollDampingChoice::decay  ? ch04::RollDampingMethod::decay
             : deck.roll_damping.value == deck::RollDampingChoice::none ? ch04::RollDampingMethod::none
                                                                        : ch04::RollDampingMethod::ikeda;
  if (!ship.loading.free_modes[3]) o.method = ch04::RollDampingMethod::none;  // roll held
  o.roll_amplitude = deg_to_rad(deck.roll_amplitude_deg.value);
  // Default keel middle (BILGE_KEEL without x): the middle of the largest sections. On a box, a
  // barge or a hull with a parallel middle body several sections share the largest area (equal
  // within 1e-6 of it, the round-off of the section integration); the keel is centred between the
  // first and the last of them, i.e. on the parallel middle body, not at the first one (which put
  // it at x = 0 on a box and outside the stations: guards issue 27 item 1).
  double largest = 0.0;
  for (const auto& s : ship.sections) largest = std::max(largest, s.area);
  double x_first = 0.0, x_last = 0.0;
  int n_largest = 0;
  for (const auto& s : ship.sections) {
    if (s.area < largest * (1.0 - 1e-6)) continue;
    if (n_largest++ == 0) x_first = s.x;
    x_last = s.x;
  }
  const double x_mid = 0.5 * (x_first + x_last);
  const std::string placed =
      n_largest > 1 ? fmt::format("the middle of the {} largest sections, x = {:.3f} .. {:.3f} m", n_largest, x_first,
                                  x_last)
                    : std::string("the largest section");
  for (const auto& k : deck.bilge_keels)
    o.bilge_keels.push_back({k.length, k.breadth, k.x_given ? k.x_centre : x_mid, k.x_given ? "" : placed});
  for (const auto& d : deck.roll_decays) {
    ch04::DecayCurve c{d.speed_ms, {}};
    for (const auto& [amp_deg, kappa] : d.points) c.points.emplace_back(deg_to_rad(amp_deg), kappa);
    o.decay.push_back(std::move(c));
  }
  const auto& r = deck.resistance.value;
  for (std::size_t i = 0; i + 1 < r.size(); i += 2) o.resistance.emplace_back(r[i], r[i + 1]);
  o.form_factor = deck.form_factor.value;
  o.section_method = deck.section_close_fit.value ? ch03::SectionMethod::close_fit : ch03::SectionMethod::lewis;
  return o;
}

/// SPECTRUM and SPREADING cards as ch.10 sea states.
std::vector<ch10::SeaStateSpec> sea_states(const deck::Deck& deck) {
  std::vector<ch10::SeaStateSpec> out;
  for (const auto& c : deck.spectra) {
    ch10::SeaStateSpec s;
    s.name = c.name;
    s.kind = c.type == deck::SpectrumType::neumann         ? ch10::SpectrumKind::neumann
             : c.type == deck::SpectrumType::bretschneider ? ch10::SpectrumKind::bretschneider
             : c.type == deck::SpectrumType::jonswap       ? ch10::SpectrumKind::jonswap
                                                           : ch10::SpectrumKind::table;
    s.h13 = c.h13;
    s.period = c.period;
    s.period_kind = c.period_kind == deck::SpectrumPeriod::t1   ? ch10::PeriodKind::t1
                    : c.period_kind == deck::SpectrumPeriod::t2 ? ch10::PeriodKind::t2
                                                                : ch10::PeriodKind::tp;
    s.gamma = c.gamma;
    s.table_omegas = c.table_omegas;
    s.table_density = c.table_density;
    s.spreading_n = deck.spreading_n.value;
    out.push_back(std::move(s));
  }
  return out;
}

/// The ch.8 and ch.9 inputs ch.11 needs to recompute them for the motions it re-solves.
struct LoadInputs {
  const std::vector<ch03::LewisForm>* lewis = nullptr;
  std::optional<ch08::Options> loads;  ///< unset: no ch.8 loads in this run
  ch09::Options added_resistance;      ///< the run's, with its orbital velocities (computed once)
  ch05::Options coefficients;          ///< the run's ch.5 options (ch.11 solves extra frequencies)
  ch06::Options wave;                  ///< the run's ch.6 options
};

/// ch.11: statistics of every response (motions of G with velocities and accelerations, POINTs,
/// loads when ch.8 ran), mean added resistance, green water / slamming at the POINTs (a point above
/// the still-water line counts green water, one below it slamming), roll linearised per sea state.
ch11::Statistics statistics_of_run(const deck::Deck& deck, const ch02::Ship& ship, const ch02::Conditions& cond,
                                   const ch05::ShipCoefficients& coefficients, const ch06::WaveLoads& wave_loads,
                                   const ch07::MotionOptions& motion, const ch07::Rao& rao,
                                   const ch07::PointMotions& pm, const ch08::StructuralLoads& loads,
                                   const ch09::AddedResistance& added_resistance,
                                   const std::vector<ch10::WaveSpectrum>& spectra, const LoadInputs& load_inputs) {
  if (spectra.empty()) return {};
  const ch11::Water water{ship.g, cond.water_depth};
  ch11::RunInputs in;
  in.ship = &ship;
  in.rao = &rao;
  in.points = pm.points;
  in.loads = &loads;
  in.added_resistance = &added_resistance;
  in.roll = {&coefficients, &wave_loads, motion};
  in.omega_e_floor = coefficients.omega_e_floor;
  // ch.8 / ch.9 again for the motions with the roll linearised per sea state (ch.11 asks for the
  // cases it re-solved). Their warnings were given by the run's own ch.8 / ch.9 already.
  // (Called from several threads at once: nothing shared is written.)
  if (load_inputs.loads && !loads.empty())
    in.loads_for = [&](const ch07::Rao& m, const ch07::CaseSelection& sel) {
      Diagnostics quiet;
      ch08::Options o = *load_inputs.loads;
      o.only = &sel;
      return ch08::structural_loads(ship, cond, *load_inputs.lewis, coefficients, m, o, quiet);
    };
  if (!added_resistance.empty())
    in.added_resistance_for = [&](const ch07::Rao& m, const ch07::CaseSelection& sel) {
      Diagnostics quiet;
      ch09::Options o = load_inputs.added_resistance;
      o.only = &sel;
      return ch09::added_resistance(ship, *load_inputs.lewis, cond, coefficients, wave_loads, m, o, quiet);
    };
  // ch.5 and ch.6 at the extra wave frequencies of ch.11's own grid (issue 17), one speed and
  // heading at a time, from one section table for the whole encounter range of the run (5 % beyond
  // its largest |omega_e|: the clusters lie between the deck's points, where |omega_e| may be larger).
  double we_hi = 0.0;
  for (const auto& v : coefficients.values)
    if (!v.empty()) we_hi = std::max(we_hi, v.back().omega_e);
  std::optional<ch05::SectionTable> table;
  if (we_hi > coefficients.omega_e_floor)
    table.emplace(ship, *load_inputs.lewis, coefficients.omega_e_floor, 1.05 * we_hi, load_inputs.coefficients);
  if (table)
    in.solve_case = [&](std::size_t speed, std::size_t heading, const std::vector<double>& omegas) {
      ch02::Conditions c = cond;
      c.speeds.speeds_ms = {cond.speeds.speeds_ms[speed]};
      c.speeds.froude = {cond.speeds.froude[speed]};
      c.headings.headings_rad = {cond.headings.headings_rad[heading]};
      c.frequencies.omegas = omegas;
      ch05::Options o5 = load_inputs.coefficients;
      o5.table = &*table;
      o5.threads = 1;  // ch.11 runs the cases in parallel
      ch06::Options o6 = load_inputs.wave;
      o6.threads = 1;
      Diagnostics quiet;  // the run's ch.5 gave the warnings (floored omega_e) for the deck's points
      ch11::CaseData d;
      d.coefficients = ch05::ship_coefficients(ship, *load_inputs.lewis, c, o5, quiet);
      d.loads = ch06::wave_loads(ship, *load_inputs.lewis, c, d.coefficients, o6);
      return d;
    };
  std::vector<double> x, b;
  for (const auto& s : ship.sections) {
    x.push_back(s.x);
    b.push_back(s.breadth);
  }
  ch11::EventOptions& o = in.event_options;
  o.swell = {deck.swell_up.value[0], deck.swell_up.value[1]};
  o.breadth = ship.breadth;
  o.entrance_length = ch11::entrance_length(x, b, ship.lpp);
  o.critical_velocity = ch11::ochi_critical_velocity(ship.lpp, ship.g, deck.slam_threshold.value);
  o.slam_speed_term = deck.slam_speed_term.value;
  for (const auto& p : pm.points) {
    const bool above = p.z > ship.draught;
    in.sites.push_back({p.name, p.x, above ? p.z - ship.draught : ship.draught - p.z, above,
                        above && p.x >= ship.lpp - o.entrance_length});
  }
  return ch11::run_statistics(in, spectra, water);
}
/// Loads are computed for OUTPUT loads (or all) or when any ch.8 card is given.
bool wants_loads(const deck::Deck& deck) {
  bool out = !deck.mass_distribution.empty() || deck.cuts.given || deck.torsion_axis.given;
  if (deck.output_parts.given)
    for (const auto& w : deck.output_parts.value) out = out || w == "loads" || w == "all";
  return out;
}
ch08::Options ch08_options(const deck::Deck& deck, const ch06::Options& wave, const ch04::ViscousDamping* viscous) {
  ch08::Options o;
  for (const auto& m : deck.mass_distribution) o.mass.push_back({m.x_aft, m.x_fore, m.mass, m.xg, m.zg, m.kxx, m.loc});
  o.cuts = deck.cuts.value;
  o.cuts_loc = deck.cuts.loc;
  o.torsion_axis = deck.torsion_axis.value;
  o.torsion_axis_given = deck.torsion_axis.given;
  o.end_terms = deck.end_terms.value;
  o.wave = wave;
  o.viscous = viscous;
  return o;
}
/// Wall time of each chapter, for `--timing` and the benchmark (bookkeeping only).
struct ChapterClock {
  std::vector<std::pair<std::string, double>>* out;
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  void lap(const char* chapter) {
    if (out == nullptr) return;
    const auto now = std::chrono::steady_clock::now();
    out->emplace_back(chapter, std::chrono::duration<double>(now - last).count());
    last = now;
  }
};

}  // namespace

Results run_case(const deck::Deck& deck, Diagnostics& diag, const RunOptions& options) {
  ChapterClock clock{options.timings};
  ch02::Ship ship = ch02::build_ship(deck, diag);                            // ch.2
  ch02::Conditions conditions = ch02::build_conditions(deck, ship, diag);    // ch.2
  clock.lap("ch.2 ship and hydrostatics");
  std::vector<ch03::LewisForm> lewis = ch03::lewis_forms(ship, diag);        // ch.3 intro
  ch03::SectionCoefficients sections_2d =                                    // ch.3.2-3.4
      ch03::section_coefficients(ship, lewis, conditions.frequencies.omegas, diag, options.threads,
                                 deck.section_close_fit.value ? ch03::SectionMethod::close_fit
                                                              : ch03::SectionMethod::lewis);
  clock.lap("ch.3 2-D coefficients");
  ch05::Options ch05_options;                                                // ch.5 (deck: END_TERMS)
  ch05_options.end_terms = deck.end_terms.value;
  ch05_options.threads = options.threads;
  ch05_options.surge = deck.surge_longitudinal_lewis.value ? ch05::SurgeMethod::longitudinal_lewis
                                                           : ch05::SurgeMethod::sargent_kaplan;
  ch05_options.section_method = deck.section_close_fit.value ? ch03::SectionMethod::close_fit
                                                              : ch03::SectionMethod::lewis;
  ch04::Options viscous_options = ch04_options(deck, ship);
  if (viscous_options.method == ch04::RollDampingMethod::decay) {
    // The decay route subtracts from the test the potential b44 that ch.7 takes from ch.5: ch.5's
    // own strip integration at (V, omega), on the sections solved directly at omega.
    viscous_options.potential_b44 = [&ship, &lewis, ch05_options](double speed, double omega) {
      ch05::Options o = ch05_options;
      o.method = ch05::EncounterMethod::direct;
      const ch05::SectionTable table(ship, lewis, omega, omega, o);
      return ch05::strip_coefficients(ship, table.at(omega), speed, o).B(idx(Dof::roll), idx(Dof::roll));
    };
  }
  ch04::ViscousDamping viscous =                                             // ch.4
      ch04::viscous_damping(ship, lewis, conditions.speeds, viscous_options, diag);
  clock.lap("ch.4 viscous damping");
  ch05::ShipCoefficients coefficients = ch05::ship_coefficients(ship, lewis, conditions, ch05_options, diag);
  clock.lap("ch.5 hydromechanic coefficients");
  ch06::Options ch06_options;                                                // ch.6 (deck: ORBITAL_VELOCITY)
  ch06_options.end_terms = deck.end_terms.value;
  ch06_options.threads = options.threads;
  ch06_options.orbital = deck.orbital_velocity.value == deck::OrbitalVelocity::equivalent_elevation
                             ? ch06::OrbitalVelocity::equivalent_elevation
                             : ch06::OrbitalVelocity::area_mean;
  ch06::WaveLoads wave_loads = ch06::wave_loads(ship, lewis, conditions, coefficients, ch06_options);
  clock.lap("ch.6 wave loads");
  ch07::MotionOptions ch07_options;                                          // ch.7.1 (+ ch.4 damping)
  ch07_options.viscous = &viscous;
  ch07_options.wave_amplitude = deck.wave_amplitude.value;
  ch07_options.threads = options.threads;
  ch07_options.course_keeping = {deck.course_keeping.value[0], deck.course_keeping.value[1]};
  ch07::Rao rao = ch07::motions(ship, coefficients, wave_loads, ch07_options);
  std::vector<ch07::PointOfInterest> points;                                // ch.7.2-7.3 (deck: POINT)
  for (const auto& p : deck.points) points.push_back({p.name, p.x, p.y, p.z});
  ch07::PointMotions point_motions = ch07::point_motions(ship, rao, points);
  clock.lap("ch.7 motions");
  LoadInputs load_inputs;  // for ch.11, which recomputes ch.8 and ch.9 for the motions it re-solves
  load_inputs.lewis = &lewis;
  load_inputs.coefficients = ch05_options;
  load_inputs.wave = ch06_options;
  if (wants_loads(deck)) {
    load_inputs.loads = ch08_options(deck, ch06_options, ch07_options.viscous);
    load_inputs.loads->course_keeping = ch07_options.course_keeping;  // the same rudder moment as ch.7
  }
  ch08::StructuralLoads structural_loads =                                   // ch.8 (structural loads)
      load_inputs.loads ? ch08::structural_loads(ship, conditions, lewis, coefficients, rao, *load_inputs.loads, diag)
                        : ch08::StructuralLoads{};
  clock.lap("ch.8 structural loads");
  ch09::Options ch09_options;                                                // ch.9 (deck: END_TERMS)
  ch09_options.end_terms = deck.end_terms.value;
  // its speed-independent part, computed once (ch.11 runs ch.9 again per sea state)
  const ch09::OrbitalVelocities orbital = ch09::orbital_velocities(ship, lewis, conditions, wave_loads, ch09_options);
  ch09_options.orbital = &orbital;
  load_inputs.added_resistance = ch09_options;
  ch09::AddedResistance added_resistance =
      ch09::added_resistance(ship, lewis, conditions, coefficients, wave_loads, rao, ch09_options, diag);
  clock.lap("ch.9 added resistance");
  std::vector<ch10::WaveSpectrum> spectra =                                  // ch.10
      ch10::wave_spectra(sea_states(deck), conditions.frequencies.omegas);
  clock.lap("ch.10 wave spectra");
  ch11::Statistics statistics =                                              // ch.11
      statistics_of_run(deck, ship, conditions, coefficients, wave_loads, ch07_options, rao, point_motions,
                        structural_loads, added_resistance, spectra, load_inputs);
  {  // the frequency grid check of ch.11 (issue 17)
    std::size_t n = 0;
    const ch11::StatisticsEntry* worst = nullptr;
    for (const auto& e : statistics.responses)
      if (e.stats.grid_change > ch11::grid_warning_level) {
        ++n;
        if (worst == nullptr || e.stats.grid_change > worst->stats.grid_change) worst = &e;
      }
    if (worst != nullptr)
      diag.warning(fmt::format("ch.11: {} statistics change by more than {:.0f} % of m0 when the spacing of the "
                               "frequency grid near the resonances is halved; the largest, {:.2f} %, is {} in sea "
                               "state {} at {:.3f} m/s, heading {:.1f} deg (see FREQUENCY GRID CHECK)",
                               n, 100.0 * ch11::grid_warning_level, 100.0 * worst->stats.grid_change, worst->response,
                               spectra[worst->sea_state].spec.name, worst->speed_ms, rad_to_deg(worst->heading_rad)));
  }
  clock.lap("ch.11 statistics");
  return Results{std::move(ship),         std::move(conditions), std::move(lewis),
                 std::move(sections_2d),  std::move(viscous), std::move(coefficients), std::move(wave_loads),
                 std::move(rao),          std::move(point_motions), std::move(added_resistance),
                 std::move(spectra),      std::move(statistics), std::move(structural_loads)};
}

}  // namespace seastrip
