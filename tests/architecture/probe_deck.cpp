// Include-isolation probe (tests/architecture/run_include_probes.cmake), built with the usage
// requirements of seastrip_ch07 only: ch.2 links the deck privately, so no later chapter finds
// deck/deck.hpp, and this must fail to compile with "No such file" for it.
#include "deck/deck.hpp"

int seastrip_probe_deck() { return 0; }
