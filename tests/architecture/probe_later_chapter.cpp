// Include-isolation probe (tests/architecture/run_include_probes.cmake), built with the usage
// requirements of seastrip_ch05 only: a ch.7 header is not reachable from ch.5, so this must
// fail to compile with "No such file" for it.
#include "ch07_motions/ch07_motions.hpp"

int seastrip_probe_later_chapter() { return 0; }
