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
  double x = 0.0;  ///< position, forward of the aft perpendicular [m]
  std::vector<OffsetPoint> points;  ///< from the keel upwards
  SourceLoc loc;                    ///< of the STATION keyword
};

enum class SpeedUnit { knots, metres_per_second, froude };
enum class FrequencyKind { omega, omega_range, wave_length_ratio };

struct Deck {
  std::string path;                   ///< deck file as given
  std::vector<std::string> lines;     ///< the main file's lines (for the echo), line ends removed
  Given<std::string> title;
  Given<double> rho{1025.0};          ///< water density [kg/m^3]
  Given<double> g{9.81};              ///< acceleration of gravity [m/s^2]
  Given<double> lpp;                  ///< length between perpendiculars [m]
  Given<double> breadth;              ///< moulded breadth [m]
  Given<double> draught;              ///< draught [m] (even keel)
  Given<double> depth;                ///< moulded depth [m], optional
  std::vector<StationCard> stations;
  Given<double> kg;                   ///< centre of gravity above base [m]
  Given<double> gm;                   ///< transverse metacentric height [m] (alternative to KG)
  Given<double> lcg;                  ///< centre of gravity forward of AP [m]; default: LCB
  Given<std::array<double, 3>> gyradii;  ///< k_xx, k_yy, k_zz [m]
  Given<double> mass;                 ///< ship mass [kg]; default rho * volume
  Given<std::vector<double>> speeds;  ///< as given, in speed_unit
  SpeedUnit speed_unit = SpeedUnit::knots;
  Given<std::vector<double>> headings_deg;  ///< wave headings [deg], 180 = head seas
  Given<std::vector<double>> frequencies;   ///< values of frequency_kind
  FrequencyKind frequency_kind = FrequencyKind::omega;
  Given<double> water_depth{std::numeric_limits<double>::infinity()};  ///< [m]; inf = deep
  Given<std::array<bool, 6>> free_modes{{true, true, true, true, true, true}};
  Given<std::vector<std::string>> output_parts;  ///< OUTPUT card words (lower case)
};

}  // namespace seastrip::deck
