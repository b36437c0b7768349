// core/dof.hpp — the six degrees of freedom of the ship, 0-based for Eigen indexing.
// The report's 1-based names (a33, b44, ...) appear only as commented local aliases.
#pragma once

#include <array>
#include <string_view>

namespace seastrip {

enum class Dof : int { surge = 0, sway = 1, heave = 2, roll = 3, pitch = 4, yaw = 5 };

inline constexpr int n_dof = 6;
inline constexpr std::array<Dof, 6> all_dofs{Dof::surge, Dof::sway, Dof::heave, Dof::roll, Dof::pitch, Dof::yaw};

constexpr int idx(Dof d) { return static_cast<int>(d); }

constexpr std::string_view name(Dof d) {
  constexpr std::array<std::string_view, 6> names{"surge", "sway", "heave", "roll", "pitch", "yaw"};
  return names[static_cast<std::size_t>(d)];
}

/// Rotational modes carry [rad] where translations carry [m].
constexpr bool is_rotation(Dof d) { return idx(d) >= 3; }

}  // namespace seastrip
