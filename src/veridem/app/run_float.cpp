// The library in float: the precision-generic entry points, and everything
// whose header declares it compiled once per precision (the VERIDEM_*
// lines below; protocol/compiled_models.hpp for the models other files
// use by name).  One translation unit per precision keeps compile time
// and memory per unit small (docs/building.md).
#include "veridem/app/collide_impl.hpp"
#include "veridem/app/measure_impl.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/run_scene_impl.hpp"

namespace veridem {
template RunSummary run_scene_in<float>(const Scene&, const RunOptions&);
template CollideResult collide_in<float>(const CollideInput&);
template ModuliReport measure_moduli_in<float>(const ModuliRequest&);
VERIDEM_NETWORK_RESPONSE(, float)
VERIDEM_WRITE_RUN(, float)
VERIDEM_READ_STATE(, float)
VERIDEM_READ_GOLDEN_STATE(, float)
VERIDEM_CHECKPOINT(, float)
VERIDEM_STARTING_POINT(, float)
VERIDEM_RUN_STAGES(, float)
VERIDEM_STAGE_RUNNER(, float)
VERIDEM_CELL_GRID(, float)
VERIDEM_CELL_LIST(, float)
VERIDEM_CUBIC_LATTICE(, float)
VERIDEM_HCP_LATTICE(, float)
VERIDEM_COLLISION_SYSTEM(, float)
VERIDEM_RANDOMISE_POSITIONS(, float)
VERIDEM_MODELS_IN(, float)
}  // namespace veridem
