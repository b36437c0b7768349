// cli/template.hpp — `seastrip template`: a commented starter deck, generated from the keyword table.
#pragma once

#include <string>

namespace seastrip::cli {

/// A complete, runnable deck (a small box-like hull) with every supported keyword explained.
std::string starter_deck();

}  // namespace seastrip::cli
