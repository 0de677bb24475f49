// The words every golden file defines for its reader: the conventions its
// values follow and the flags that say what a case probes
// (docs/golden-format.md).  A case may only carry flags listed here.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace veridem::golden {

using Glossary = std::vector<std::pair<std::string, std::string>>;

inline const Glossary& conventions() {
  static const Glossary c{
      {"units", "SI throughout: m, kg, s, N, Pa, J"},
      {"stress", "sigma = (1/V) sum_c f_n |l| n (x) n, compression positive, kinetic part neglected (the paper's (1/V) sum l (x) f)"},
      {"components", "3x3 tensors are row-major [[xx, xy, xz], [yx, yy, yz], [zx, zy, zz]]"},
      {"deviatoric", "Q_dev = sqrt(3/2 s:s), eq. (1) of the paper; signed Q_dev^s = (sqrt3/2)(Q_xx - Q_zz)"},
      {"strain", "true (logarithmic) strain of each box edge; probe increments are compression positive"},
      {"moduli", "B, A1, A2, G by eq. (3) of the paper with signed deviatoric increments (docs/model.md, Moduli), in Pa"},
      {"fabric", "F = (1/V) sum_p V_p sum_{c in p} n (x) n, each contact counted for both particles"},
      {"coordination", "C = 2 N_c / N; C* = 2 N_c* / N* after removing particles with fewer than 4 contacts, repeatedly"},
      {"contact", "two particles touch while r_i + r_j - |l| > 0, l the minimum-image branch vector from i to j"},
      {"contact_end", "overlap: a pair interacts while it overlaps (the force may turn tensile); force: f_n = max(0, k delta + gamma d delta/dt)"},
      {"force", "f_n = k delta + gamma d delta/dt along n (repulsive positive); background -gamma_b v on every particle"},
      {"velocities", "peculiar: relative to the affine flow of a deforming box"},
      {"ids", "particles are numbered 0 ... N-1 in the order of input/particles/all; a contact is the row (i, j), i < j"},
  };
  return c;
}

inline const Glossary& flag_meanings() {
  static const Glossary f{
      {"collision", "a head-on collision of two free spheres: restitution, contact time, trajectory"},
      {"oblique", "the line of centres is not a coordinate axis: tests the vector algebra in 3-D"},
      {"equal-masses", "two spheres of the same radius"},
      {"unequal-masses", "two spheres of different radii: the reduced mass differs from half of either mass"},
      {"undamped", "no dashpot and no background dissipation: elastic, e = 1 exactly"},
      {"hertz", "the Hertzian spring f_n = (4/3) E* sqrt(R*) delta^(3/2) (hertz_spring) instead of the linear spring"},
      {"dashpot", "a normal dashpot gamma acts during contact"},
      {"background", "background dissipation -gamma_b v acts on every particle, also in free flight"},
      {"strong-damping", "damping ratio eta/omega0 near or above 1/sqrt2, where the force end changes branch"},
      {"overdamped", "eta > omega0: no oscillation; only the force end ends the contact"},
      {"overlap-end", "the contact ends when the overlap returns to zero (the paper's model)"},
      {"force-end", "the contact ends when k delta + gamma d delta/dt reaches zero (never tensile)"},
      {"coarse-dt", "dt = t_c / 50, the paper's time step"},
      {"fine-dt", "dt = t_c / 200"},
      {"trajectory", "positions and velocities at every step, for codes with the same integrator"},
      {"exact-trajectory", "positions and velocities at every step from the exact solution, for any scheme accurate enough"},
      {"event-accurate", "judged against the exact solution with a fourth-order bound: for schemes that locate contact start and end inside the step (scheme event-accurate)"},
      {"static", "a fixed configuration: contact detection and the contact sums, no dynamics"},
      {"periodic-boundary", "contacts across the periodic boundary (minimum image)"},
      {"polydisperse-w3", "radii uniform with w = r_max/r_min = 3, the paper's polydispersity"},
      {"rattlers", "the packing has particles with fewer than 4 contacts: C and C* differ"},
      {"near-jamming", "volume fraction near jamming (nu ~ 0.66): small overlaps, small stresses"},
      {"dense", "volume fraction well above jamming"},
      {"lattice-fcc", "an ideal face-centred cubic lattice of equal spheres"},
      {"lattice-sc", "an ideal simple cubic lattice: no shear rigidity from normal springs, unstable to relaxation"},
      {"moduli", "the four moduli B, A1, A2, G of eq. (3)"},
      {"closed-form", "the expected values are closed forms of the ideal state"},
      {"relaxed", "a packing relaxed to static equilibrium"},
      {"isotropic", "prepared by isotropic compression only"},
      {"anisotropic", "sheared before it was relaxed: anisotropic by the shear, not only by finite size (A1, A2 > 0)"},
      {"energy", "energy time series"},
      {"fixed-box", "the box does not deform"},
      {"deforming-box", "the box deforms affinely (compression or pure shear)"},
      {"persistent-contacts", "no contact opens or closes over the case: the dynamics stays smooth and comparable step by step"},
      {"protocol", "the paper's pure-shear protocol, reduced in size"},
      {"statistic", "quantities comparable only as statistics over samples (chaotic decorrelation)"},
      {"short-horizon", "a short stretch of a chaotic run, comparable step by step before round-off differences grow"},
  };
  return f;
}

}  // namespace veridem::golden
