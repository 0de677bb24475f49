#include "veridem/golden/families.hpp"

namespace veridem::golden {

const std::vector<Family>& families() {
  static const std::vector<Family> all{
      {"collisions",
       "veridem golden cases: head-on collisions of two spheres (linear spring, dashpot, background damping, both "
       "contact ends, two time steps; and undamped ones with the Hertzian spring, flag hertz). Each case gives the exact restitution e, contact time t_c and largest overlap "
       "of its inputs with a tolerance derived from dt (any consistent integrator passes), and veridem's velocity-"
       "Verlet trajectory at every step with a round-off tolerance (for codes with the same scheme). The cases "
       "named *-event-accurate repeat the linear ones for schemes accurate across contact start and end: e, t_c, "
       "max_overlap and the trajectory from the exact solution, with a fourth-order bound. Inputs: "
       "input/particles/all, input/parameters, input/scene. Format: docs/golden-format.md.",
       false, collision_ids, collision_cases},
      {"packings",
       "veridem golden cases: static packings of 2 to 1000 spheres. Each case gives the contact list, the net force on "
       "every particle, stress, fabric, their invariants, coordination with and without rattlers, volume fraction and "
       "elastic energy of its input configuration, computed by brute force in 50 digits, with the round-off of a double "
       "code as tolerance. Inputs: input/particles/all, input/parameters (k), input/scene. Format: docs/golden-format.md.",
       false, packing_ids, packing_cases},
      {"lattices",
       "veridem golden cases: ideal FCC and simple cubic lattices of equal spheres at overlaps 1e-4, 1e-3, 1e-2 of the "
       "diameter. Each case gives the moduli B, A1, A2, G of eq. (3) and the pressure, in closed form (50 digits), with "
       "tolerances that admit a secant strain probe of amplitude <= 1e-6. Inputs: input/particles/all, "
       "input/parameters, input/scene. Format: docs/golden-format.md.",
       false, lattice_ids, lattice_cases},
      {"energy",
       "veridem golden cases: kinetic and elastic energy series of 128 spheres set moving near equilibrium, undamped "
       "and damped, fixed box, compression and pure shear. The values are veridem's velocity-Verlet run in double, "
       "comparable step by step for codes with the same scheme (round-off tolerance). Inputs: input/particles/all, "
       "input/parameters, input/scene. Format: docs/golden-format.md.",
       false, energy_ids, energy_cases},
      {"moduli",
       "veridem golden cases: the moduli B, A1, A2, G of eq. (3) of relaxed random packings of 128 spheres (w = 3), isotropic "
       "at three volume fractions and after pure shear. The values are the tangent moduli by the Hessian route in float128; the "
       "tolerance admits the tangent or a strain probe with |e| <= 1e-6 relaxed to tau <= 1e-10, and veridem's own probes pass "
       "it. Inputs: input/particles/all (at rest), input/parameters, input/scene. Format: docs/golden-format.md.",
       true, moduli_ids, moduli_cases},
      {"protocol",
       "veridem golden cases: a reduced run of the paper's protocol (128 spheres, w = 3, v_i = 0.751, pure shear). A short "
       "horizon of the shear is comparable step by step for codes with veridem's scheme (P, sigma_dev, F_v, F_dev, C*); the "
       "whole path only as means over independent samples, with tolerances from the sample-to-sample spread (P, sigma_dev, "
       "F_v, F_dev, C* and B, A1, A2, G along the path). Inputs: input/particles/all, input/parameters, input/scene. Format: "
       "docs/golden-format.md.",
       true, protocol_ids, protocol_cases},
  };
  return all;
}

}  // namespace veridem::golden
