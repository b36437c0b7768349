// libFuzzer target: the deck reader, the checks of meaning and the ship definition must never
// crash, hang or trip a sanitizer, whatever bytes they are given. Any crash found becomes a
// bad-deck test in tests/bad_decks/.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ch02_ship/ch02_ship.hpp"
#include "ch03_potential_2d/ch03_potential_2d.hpp"
#include "core/error.hpp"
#include "deck/parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 20000) return 0;  // a deck, not a disk image
  const std::string text(reinterpret_cast<const char*>(data), size);
  seastrip::Diagnostics diag;
  try {
    const auto deck = seastrip::deck::read_deck_from_text("fuzz.dat", text, diag);
    (void)diag.render();
    if (diag.n_errors() != 0) return 0;
    const auto ship = seastrip::ch02::build_ship(deck, diag);
    (void)seastrip::ch02::build_conditions(deck, ship, diag);
    (void)seastrip::ch03::lewis_forms(ship, diag);
  } catch (const seastrip::Error&) {
    // a clean, reported failure is fine
  }
  return 0;
}
