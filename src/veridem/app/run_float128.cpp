// The library in float128: the precision-generic entry points, and everything
// whose header declares it compiled once per precision (the VERIDEM_*
// lines below; protocol/compiled_models.hpp for the models other files
// use by name).  One translation unit per precision keeps compile time
// and memory per unit small (docs/building.md).
#include "veridem/app/collide_impl.hpp"
#include "veridem/app/measure_impl.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/run_scene_impl.hpp"

namespace veridem {
template RunSummary run_scene_in<float128>(const Scene&, const RunOptions&);
template CollideResult collide_in<float128>(const CollideInput&);
template ModuliReport measure_moduli_in<float128>(const ModuliRequest&);
VERIDEM_NETWORK_RESPONSE(, float128)
VERIDEM_WRITE_RUN(, float128)
VERIDEM_READ_STATE(, float128)
VERIDEM_READ_GOLDEN_STATE(, float128)
VERIDEM_CHECKPOINT(, float128)
VERIDEM_STARTING_POINT(, float128)
VERIDEM_RUN_STAGES(, float128)
VERIDEM_STAGE_RUNNER(, float128)
VERIDEM_CELL_GRID(, float128)
VERIDEM_CELL_LIST(, float128)
VERIDEM_CUBIC_LATTICE(, float128)
VERIDEM_HCP_LATTICE(, float128)
VERIDEM_COLLISION_SYSTEM(, float128)
VERIDEM_RANDOMISE_POSITIONS(, float128)
VERIDEM_MODELS_IN(, float128)
}  // namespace veridem
