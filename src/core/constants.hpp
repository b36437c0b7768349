// core/constants.hpp — numbers and unit conversions. SI inside; degrees and knots only at I/O.
#pragma once

#include <numbers>

namespace seastrip {

inline constexpr double pi = std::numbers::pi;
inline constexpr double euler_gamma = 0.57721566490153286061;  ///< Euler's constant gamma_E
inline constexpr double knot = 1852.0 / 3600.0;                ///< one knot [m/s]

constexpr double deg_to_rad(double deg) { return deg * pi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / pi; }

inline constexpr double default_water_density = 1025.0;  ///< sea water [kg/m^3]
inline constexpr double default_gravity = 9.81;          ///< [m/s^2]

}  // namespace seastrip
