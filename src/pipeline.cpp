// pipeline.cpp — one call per Report 815 chapter, in report order; no hidden steps.
#include "pipeline.hpp"

namespace seastrip {

Results run_case(const deck::Deck& deck, Diagnostics& diag) {
  ch02::Ship ship = ch02::build_ship(deck, diag);                            // ch.2
  ch02::Conditions conditions = ch02::build_conditions(deck, ship, diag);    // ch.2
  std::vector<ch03::LewisForm> lewis = ch03::lewis_forms(ship, diag);        // ch.3 intro
  ch03::SectionCoefficients sections_2d =                                    // ch.3.2-3.4
      ch03::section_coefficients(ship, lewis, conditions.frequencies.omegas, diag);
  return Results{std::move(ship), std::move(conditions), std::move(lewis), std::move(sections_2d)};
}

}  // namespace seastrip
