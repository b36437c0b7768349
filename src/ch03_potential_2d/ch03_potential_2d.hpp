// ch03_potential_2d/ch03_potential_2d.hpp — Report 815 ch.3: two-dimensional potential
// coefficients of every section.
//
// What: the Lewis form of every section (ch.3 introduction), and its 2-D added mass and damping
// in sway, heave and roll and their couplings at given frequencies of oscillation
// (ch.3.2-3.4, multipole.hpp). Inputs: ch02::Ship. Outputs: SectionCoefficients.
// Validity: deep water, zero speed (speed effects are added in ch.5 by the strip theory
// operator); the frequency is the encounter frequency of the run.
#pragma once

#include <vector>

#include "ch02_ship/ch02_ship.hpp"
#include "ch03_potential_2d/close_fit.hpp"
#include "ch03_potential_2d/lewis.hpp"
#include "ch03_potential_2d/multipole.hpp"
#include "core/diagnostics.hpp"

namespace seastrip::ch03 {

/// Lewis forms of all sections, in ship order. Clipped or guarded sections give a warning
/// naming the section.
std::vector<LewisForm> lewis_forms(const ch02::Ship& ship, Diagnostics& diag);

/// 2-D method of the sections (deck card SECTION_METHOD).
enum class SectionMethod {
  lewis,      ///< Lewis form of B_s, D_s, A_s; Ursell-Tasai multipoles (multipole.hpp)
  close_fit,  ///< Frank's close-fit sources on the wet contour (close_fit.hpp)
};

/// The method a section is actually solved with: close_fit needs a wet contour of at least two
/// points reaching the centre line and the waterline; otherwise (and for lewis) lewis.
SectionMethod section_method_used(const ch02::Section& section, SectionMethod wanted);

/// The wet contour of a section as close-fit offsets (half-breadth, depth below the waterline).
std::vector<ContourPoint> close_fit_contour(const ch02::Section& section);

/// One section at one frequency by the method section_method_used(section, wanted).
SectionHydrodynamics solve_ship_section(const ch02::Section& section, const LewisForm& form,
                                        SectionMethod wanted, double omega, double rho, double g);

/// 2-D coefficients of every section at every frequency: values[section][frequency].
struct SectionCoefficients {
  std::vector<double> omegas;  ///< frequencies of oscillation [rad/s]
  std::vector<std::vector<SectionHydrodynamics>> values;
  std::vector<SectionMethod> methods;  ///< method used per section
  [[nodiscard]] std::size_t n_sections() const { return values.size(); }
  [[nodiscard]] std::size_t n_frequencies() const { return omegas.size(); }
};

/// Solve every non-degenerate section at every frequency (> 0), on `threads` threads (the
/// result does not depend on the count). A poor fit gives one warning per section naming the
/// worst frequency; a non-finite result throws CalcError naming section and frequency.
SectionCoefficients section_coefficients(const ch02::Ship& ship, const std::vector<LewisForm>& forms,
                                         const std::vector<double>& omegas, Diagnostics& diag,
                                         unsigned threads = 1, SectionMethod method = SectionMethod::lewis);

}  // namespace seastrip::ch03
