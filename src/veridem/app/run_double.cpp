// The library in double: the precision-generic entry points, and everything
// whose header declares it compiled once per precision (the VERIDEM_*
// lines below; protocol/compiled_models.hpp for the models other files
// use by name).  One translation unit per precision keeps compile time
// and memory per unit small (docs/building.md).
#include "veridem/app/collide_impl.hpp"
#include "veridem/app/measure_impl.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/run_scene_impl.hpp"

namespace veridem {
template RunSummary run_scene_in<double>(const Scene&, const RunOptions&);
template CollideResult collide_in<double>(const CollideInput&);
template ModuliReport measure_moduli_in<double>(const ModuliRequest&);
VERIDEM_NETWORK_RESPONSE(, double)
VERIDEM_WRITE_RUN(, double)
VERIDEM_READ_STATE(, double)
VERIDEM_READ_GOLDEN_STATE(, double)
VERIDEM_CHECKPOINT(, double)
VERIDEM_STARTING_POINT(, double)
VERIDEM_RUN_STAGES(, double)
VERIDEM_STAGE_RUNNER(, double)
VERIDEM_CELL_GRID(, double)
VERIDEM_CELL_LIST(, double)
VERIDEM_CUBIC_LATTICE(, double)
VERIDEM_HCP_LATTICE(, double)
VERIDEM_COLLISION_SYSTEM(, double)
VERIDEM_RANDOMISE_POSITIONS(, double)
VERIDEM_MODELS_IN(, double)
}  // namespace veridem
