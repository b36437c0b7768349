// options_from_deck.hpp — the deck's cards translated, once, into the options of every chapter.
// Nothing here is physics: each field says which card it comes from; the chapters decide what the
// options mean (e.g. ch.4 places a bilge keel given without x, ch.11 picks the event sites).
#pragma once

#include <optional>
#include <vector>

#include "ch03_potential_2d/ch03_potential_2d.hpp"
#include "ch04_viscous_damping/ch04_viscous_damping.hpp"
#include "ch05_hydromechanics/ch05_hydromechanics.hpp"
#include "ch06_wave_loads/ch06_wave_loads.hpp"
#include "ch07_motions/ch07_motions.hpp"
#include "ch08_structural_loads/ch08_structural_loads.hpp"
#include "ch09_added_resistance/ch09_added_resistance.hpp"
#include "ch10_wave_spectra/ch10_wave_spectra.hpp"
#include "ch11_statistics/ch11_statistics.hpp"
#include "deck/deck.hpp"

namespace seastrip {

/// The options of every chapter for one deck. Pointers to earlier chapters' results (ch.7's and
/// ch.8's ch.4 damping, ch.9's orbital velocities) are set by run_case.
struct ChapterOptions {
  ch03::TableOptions table;    ///< SECTION_METHOD, SURGE_METHOD
  ch04::Options viscous;       ///< ROLL_DAMPING, BILGE_KEEL, ROLL_DECAY, ROLL_AMPLITUDE, RESISTANCE, FORM_FACTOR
  ch05::Options coefficients;  ///< END_TERMS
  ch06::Options wave;          ///< END_TERMS, ORBITAL_VELOCITY
  ch07::MotionOptions motion;  ///< WAVE_AMPLITUDE, COURSE_KEEPING
  std::vector<ch07::PointOfInterest> points;   ///< POINT
  std::optional<ch08::Options> loads;          ///< MASS_DISTRIBUTION, CUTS, TORSION_AXIS, OUTPUT loads; unset: no ch.8
  ch09::Options added_resistance;              ///< END_TERMS
  std::vector<ch10::SeaStateSpec> sea_states;  ///< SPECTRUM, SPREADING
  ch11::SwellUp swell;                         ///< SWELL_UP
  double slam_threshold = 0.0;                 ///< SLAM_THRESHOLD [-]
  bool slam_speed_term = true;                 ///< SLAM_VELOCITY
};

/// Translate a checked deck; `threads` goes to every chapter that runs in parallel.
ChapterOptions from_deck(const deck::Deck& deck, unsigned threads);

}  // namespace seastrip
