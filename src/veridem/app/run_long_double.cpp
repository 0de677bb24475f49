// The library in long double: the precision-generic entry points, and everything
// whose header declares it compiled once per precision (the VERIDEM_*
// lines below; protocol/compiled_models.hpp for the models other files
// use by name).  One translation unit per precision keeps compile time
// and memory per unit small (docs/building.md).
#include "veridem/app/collide_impl.hpp"
#include "veridem/app/measure_impl.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/run_scene_impl.hpp"

namespace veridem {
template RunSummary run_scene_in<long double>(const Scene&, const RunOptions&);
template CollideResult collide_in<long double>(const CollideInput&);
template ModuliReport measure_moduli_in<long double>(const ModuliRequest&);
VERIDEM_NETWORK_RESPONSE(, long double)
VERIDEM_WRITE_RUN(, long double)
VERIDEM_READ_STATE(, long double)
VERIDEM_READ_GOLDEN_STATE(, long double)
VERIDEM_CHECKPOINT(, long double)
VERIDEM_STARTING_POINT(, long double)
VERIDEM_RUN_STAGES(, long double)
VERIDEM_STAGE_RUNNER(, long double)
VERIDEM_CELL_GRID(, long double)
VERIDEM_CELL_LIST(, long double)
VERIDEM_CUBIC_LATTICE(, long double)
VERIDEM_HCP_LATTICE(, long double)
VERIDEM_COLLISION_SYSTEM(, long double)
VERIDEM_RANDOMISE_POSITIONS(, long double)
VERIDEM_MODELS_IN(, long double)
}  // namespace veridem
