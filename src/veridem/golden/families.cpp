#include "veridem/golden/families.hpp"

namespace veridem::golden {

const std::vector<Family>& families() {
  static const std::vector<Family> all{
      {"collisions",
       "veridem golden cases: head-on collisions of two spheres (linear spring, dashpot, background damping, both "
       "contact ends, two time steps). Each case gives the exact restitution e, contact time t_c and largest overlap "
       "of its inputs with a tolerance derived from dt (any consistent integrator passes), and veridem's velocity-"
       "Verlet trajectory at every step with a round-off tolerance (for codes with the same scheme). Inputs: "
       "input/particles/all, input/parameters, input/scene. Format: docs/golden-format.md.",
       false, collision_ids, collision_cases},
  };
  return all;
}

}  // namespace veridem::golden
