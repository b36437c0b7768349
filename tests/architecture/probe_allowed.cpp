// Include-isolation probe (tests/architecture/run_include_probes.cmake), built with the usage
// requirements of seastrip_ch05 only: ch.5 uses ch.3, so this must compile. It shows that the
// two failing probes fail because of the include roots, not because probes cannot be built.
#include "ch03_potential_2d/ch03_potential_2d.hpp"

int seastrip_probe_allowed() { return 0; }
