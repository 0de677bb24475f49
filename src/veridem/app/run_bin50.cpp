// The precision-generic entry points in bin50 (one translation unit per
// precision keeps compile time and memory per unit small).
#include "veridem/app/measure_impl.hpp"
#include "veridem/app/collide_impl.hpp"
#include "veridem/protocol/run_scene_impl.hpp"

namespace veridem {
template RunSummary run_scene_in<bin50>(const Scene&, const RunOptions&);
template CollideResult collide_in<bin50>(const CollideInput&);
template ModuliReport measure_moduli_in<bin50>(const ModuliRequest&);
}  // namespace veridem
