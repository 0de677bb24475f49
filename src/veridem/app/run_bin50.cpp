// The library in bin50: the precision-generic entry points, and everything
// whose header declares it compiled once per precision (the VERIDEM_*
// lines below; protocol/compiled_models.hpp for the models other files
// use by name).  One translation unit per precision keeps compile time
// and memory per unit small (docs/building.md).
#include "veridem/app/collide_impl.hpp"
#include "veridem/app/measure_impl.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/run_scene_impl.hpp"

namespace veridem {
template RunSummary run_scene_in<bin50>(const Scene&, const RunOptions&);
template CollideResult collide_in<bin50>(const CollideInput&);
template ModuliReport measure_moduli_in<bin50>(const ModuliRequest&);
VERIDEM_NETWORK_RESPONSE(, bin50)
VERIDEM_WRITE_RUN(, bin50)
VERIDEM_READ_STATE(, bin50)
VERIDEM_READ_GOLDEN_STATE(, bin50)
VERIDEM_CHECKPOINT(, bin50)
VERIDEM_STARTING_POINT(, bin50)
VERIDEM_RUN_STAGES(, bin50)
VERIDEM_STAGE_RUNNER(, bin50)
VERIDEM_CELL_GRID(, bin50)
VERIDEM_CELL_LIST(, bin50)
VERIDEM_CUBIC_LATTICE(, bin50)
VERIDEM_HCP_LATTICE(, bin50)
VERIDEM_COLLISION_SYSTEM(, bin50)
VERIDEM_RANDOMISE_POSITIONS(, bin50)
VERIDEM_MODELS_IN(, bin50)
}  // namespace veridem
