// pipeline.hpp — run_case(): the report's table of contents in code, one call per chapter.
#pragma once

#include <vector>

#include "ch02_ship/ch02_ship.hpp"
#include "ch03_potential_2d/ch03_potential_2d.hpp"
#include "core/diagnostics.hpp"
#include "deck/deck.hpp"

namespace seastrip {

struct Results {
  ch02::Ship ship;                           // ch.2
  ch02::Conditions conditions;               // ch.2 (the loop axes)
  std::vector<ch03::LewisForm> lewis;        // ch.3 introduction
  ch03::SectionCoefficients sections_2d;     // ch.3.2-3.4
};

/// Run the whole chain for a checked deck. Warnings go to diag; numerical failures throw CalcError.
Results run_case(const deck::Deck& deck, Diagnostics& diag);

}  // namespace seastrip
