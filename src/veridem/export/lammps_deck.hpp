// A scene as a LAMMPS input deck (docs/lammps.md): the same particles, box,
// contact law, time step and stages, so LAMMPS can be judged against veridem.
//
//   in.lammps    the deck: units si, atom_style sphere, pair granular hooke
//                with velocity damping, fix nve, fix viscous, fix deform
//                (trate, remap x) for compress and shear stages; per stage a
//                dump and thermo lines at veridem's sample steps
//   data.lammps  the initial state (positions and velocities in %.17g, exact)
//   masses.txt   veridem's masses, exact (LAMMPS would compute them from a
//                density with another rounding)
//   export.json  what a converter needs: dt, k, gamma, gamma_b, contact_end,
//                every stage's steps, strain rate and dump file
//
// The deck is written in double, LAMMPS's precision, whatever the scene's.
// Stages LAMMPS has no equivalent for (relax with veridem's equilibrium
// criterion, shear with probes) are refused with ExportRefused.
#pragma once

#include "veridem/scene/scene.hpp"

#include <stdexcept>
#include <string>

namespace veridem {

class ExportRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LammpsDeck {
  std::string input, data, masses, json;
};

// Builds every file in memory; throws ExportRefused (naming the stage) before
// anything is generated when a stage cannot be exported.
LammpsDeck lammps_deck(const Scene& scene);

// Writes the deck's files into `folder`, creating it.
void write_lammps_deck(const LammpsDeck& deck, const std::string& folder);

}  // namespace veridem
