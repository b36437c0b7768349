// deck/deck.hpp — the card deck as plain data, with the source location of every value.
// No physics here: deck/ is the only code that knows card syntax; ch02 turns a Deck into a Ship.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/diagnostics.hpp"

namespace seastrip::deck {

/// A value read from a card, with where it was read.
template <class T>
struct Given {
  Given() = default;
  Given(T v) : value(std::move(v)) {}  // NOLINT(google-explicit-constructor): a default value
  Given(T v, SourceLoc at, bool was_given) : value(std::move(v)), loc(std::move(at)), given(was_given) {}
  T value{};
  SourceLoc loc;  ///< of the keyword's first value; unknown (line 0) when defaulted
  bool given = false;
};

struct OffsetPoint {
  double y = 0.0;  ///< half-breadth, port side [m]
  double z = 0.0;  ///< height above the base line [m]
  SourceLoc loc;   ///< of the half-breadth token
};

struct StationCard {
  double x = 0.0;                   ///< position, forward of the aft perpendicular [m]
  std::vector<OffsetPoint> points;  ///< from the keel upwards
  SourceLoc loc;                    ///< of the STATION keyword
};

// Choice cards are enums whose enumerators follow the card's choices in src/deck/keywords.cpp.
enum class SpeedUnit { knots, metres_per_second, froude };
enum class FrequencyKind { omega, omega_range, wave_length_ratio };
// ch.5-7 cards
enum class OrbitalVelocity { area_mean, equivalent_elevation };  ///< ORBITAL_VELOCITY choices
enum class WaveForces { relative_motion, diffraction };          ///< WAVE_FORCES choices
enum class EndTerms { on, off };                                 ///< END_TERMS choices
enum class StripTheory { ordinary, modified };                   ///< STRIP_THEORY choices

struct PointCard {
  std::string name;
  double x = 0.0;  ///< forward of the AP [m]
  double y = 0.0;  ///< to port [m]
  double z = 0.0;  ///< above the base line [m]
  SourceLoc loc;   ///< of the POINT keyword
};
// ch.4 cards
enum class RollDampingChoice { ikeda, decay, none };            ///< ROLL_DAMPING choices
enum class SurgeMethod { sargent_kaplan, longitudinal_lewis };  ///< SURGE_METHOD choices
enum class SectionMethod { lewis, close_fit };                  ///< SECTION_METHOD choices

struct BilgeKeelCard {
  double length = 0.0;    ///< length of one keel (one of the port/starboard pair) [m]
  double breadth = 0.0;   ///< breadth (height) of the keel normal to the hull [m]
  double x_centre = 0.0;  ///< middle of the keel forward of the AP [m] (x_given = false: midship)
  bool x_given = false;
  SourceLoc loc;  ///< of the BILGE_KEEL keyword
};

struct RollDecayCard {
  double speed_ms = 0.0;                          ///< ship speed of the free-rolling test [m/s]
  std::vector<std::pair<double, double>> points;  ///< (mean amplitude [deg], extinction kappa [-])
  SourceLoc loc;                                  ///< of the ROLL_DECAY keyword
};

// ch.10-11 cards
enum class SpectrumType { neumann, bretschneider, jonswap, table };  ///< SPECTRUM types
enum class SpectrumPeriod { t1, t2, tp };                            ///< which period is given
enum class SlamVelocity { substantial, local };                      ///< SLAM_VELOCITY choices

struct SpectrumCard {
  std::string name;  ///< sea-state label
  SpectrumType type = SpectrumType::jonswap;
  double h13 = 0.0;     ///< significant wave height H_1/3 [m]
  double period = 0.0;  ///< [s]
  SpectrumPeriod period_kind = SpectrumPeriod::tp;
  double gamma = 3.3;                 ///< JONSWAP peak enhancement [-]
  std::vector<double> table_omegas;   ///< TABLE frequencies [rad/s]
  std::vector<double> table_density;  ///< TABLE S_zeta [m^2 s/rad]
  SourceLoc loc;                      ///< of the SPECTRUM keyword
};
// ch.8 cards
struct MassDistributionCard {
  double x_aft = 0.0, x_fore = 0.0;  ///< interval, forward of the AP [m]
  double mass = 0.0;                 ///< [kg] (card: t)
  double xg = 0.0;                   ///< centre of gravity forward of the AP [m]
  double zg = 0.0;                   ///< centre of gravity above the base line [m]
  double kxx = 0.0;                  ///< own roll radius of gyration [m]
  SourceLoc loc;                     ///< of the MASS_DISTRIBUTION keyword
};

/// The deck's values. Defaults are not written here: every card's default is declared once in
/// src/deck/keywords.cpp and put into the Deck by apply_defaults (given = false); a Deck is only
/// meaningful as read_deck returns it. Cards without a default value are std::optional or not given.
struct Deck {
  std::string path;                ///< deck file as given
  std::vector<std::string> lines;  ///< the main file's lines (for the echo), line ends removed
  /// The cards not given whose declared default applies: (KEYWORD, the default as the echo shows it).
  std::vector<std::pair<std::string, std::string>> defaults_used;
  Given<std::string> title;
  Given<double> rho;      ///< water density [kg/m^3]
  Given<double> g;        ///< acceleration of gravity [m/s^2]
  Given<double> lpp;      ///< length between perpendiculars [m]
  Given<double> breadth;  ///< moulded breadth [m]
  Given<double> draught;  ///< draught [m] (even keel)
  Given<double> depth;    ///< moulded depth [m], optional
  std::vector<StationCard> stations;
  Given<double> kg;                      ///< centre of gravity above base [m]
  Given<double> gm;                      ///< transverse metacentric height [m] (alternative to KG)
  Given<double> lcg;                     ///< centre of gravity forward of AP [m]; default: LCB
  Given<std::array<double, 3>> gyradii;  ///< k_xx, k_yy, k_zz [m] (default: scaled by B and L_pp)
  Given<double> mass;                    ///< ship mass [kg]; default rho * volume
  Given<std::vector<double>> speeds;     ///< as given, in speed_unit
  SpeedUnit speed_unit = SpeedUnit::knots;
  Given<std::vector<double>> headings_deg;  ///< wave headings [deg], 180 = head seas
  Given<std::vector<double>> frequencies;   ///< values of frequency_kind (default: OMEGA, computed)
  FrequencyKind frequency_kind = FrequencyKind::omega;
  Given<double> water_depth;  ///< [m]; inf = deep
  Given<std::array<bool, 6>> free_modes;
  Given<std::vector<std::string>> output_parts;  ///< OUTPUT card words (lower case)
  // ch.5-7 cards
  Given<EndTerms> end_terms;                ///< END_TERMS ON|OFF: transom terms of the strip integrals
  Given<StripTheory> strip_theory;          ///< STRIP_THEORY ORDINARY|MODIFIED: speed terms of ch.5 (and ch.6)
  Given<OrbitalVelocity> orbital_velocity;  ///< ORBITAL_VELOCITY
  Given<WaveForces> wave_forces;            ///< WAVE_FORCES
  std::vector<PointCard> points;            ///< POINT cards, in deck order
  Given<std::optional<std::array<double, 2>>> course_keeping;  ///< COURSE_KEEPING C_R [N m/rad], B_R [N m s/rad]
  Given<std::optional<std::array<double, 2>>> track_keeping;   ///< TRACK_KEEPING C_Y [N/m], B_Y [N s/m] (issue 26)
  // ch.4 cards
  Given<RollDampingChoice> roll_damping;        ///< ROLL_DAMPING
  std::vector<BilgeKeelCard> bilge_keels;       ///< BILGE_KEEL cards (pairs)
  std::vector<RollDecayCard> roll_decays;       ///< ROLL_DECAY cards
  Given<double> roll_amplitude_deg;             ///< ROLL_AMPLITUDE: amplitude for the linearisation [deg]
  Given<SurgeMethod> surge_method;              ///< SURGE_METHOD
  Given<SectionMethod> section_method;          ///< SECTION_METHOD
  Given<int> close_fit_panels;                  ///< CLOSE_FIT_PANELS: least panels on the half contour
  Given<std::optional<double>> wave_amplitude;  ///< WAVE_AMPLITUDE: regular-wave amplitude for the roll iteration [m]
  Given<std::vector<double>> resistance;        ///< RESISTANCE pairs V [m/s], R [N] (converted from kN)
  Given<std::optional<double>> form_factor;     ///< RESISTANCE ITTC57 [k]: form factor; none: empirical
  // ch.10-11 cards
  std::vector<SpectrumCard> spectra;      ///< SPECTRUM cards, in deck order
  Given<double> spreading_n;              ///< SPREADING: cos^n exponent; 0 = long-crested
  Given<std::array<double, 2>> swell_up;  ///< SWELL_UP: C_static, C_dynamic [-]
  Given<double> slam_threshold;           ///< SLAM_THRESHOLD: v_cr / sqrt(g L_pp) [-]
  Given<SlamVelocity> slam_velocity;      ///< SLAM_VELOCITY SUBSTANTIAL (i omega_e s - V theta) | LOCAL
  // ch.8 cards
  std::vector<MassDistributionCard> mass_distribution;  ///< MASS_DISTRIBUTION cards, in deck order
  Given<std::vector<double>> cuts;                      ///< CUTS: x forward of the AP [m]
  Given<double> torsion_axis;                           ///< TORSION_AXIS: height above base [m] (default T)
};

}  // namespace seastrip::deck
