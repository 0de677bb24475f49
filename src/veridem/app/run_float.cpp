// The precision-generic entry points in float (one translation unit per
// precision keeps compile time and memory per unit small).
#include "veridem/app/measure_impl.hpp"
#include "veridem/app/collide_impl.hpp"
#include "veridem/protocol/run_scene_impl.hpp"

namespace veridem {
template RunSummary run_scene_in<float>(const Scene&, const RunOptions&);
template CollideResult collide_in<float>(const CollideInput&);
template ModuliReport measure_moduli_in<float>(const ModuliRequest&);
}  // namespace veridem
