// `veridem moduli`: the four moduli of a saved state or of an ideal lattice
// built in place, by the probe route (moduli/probe.hpp) or the Hessian route
// (moduli/linear_response.hpp).  Inputs are decimal strings, read exactly in
// the precision of the measurement.
#pragma once

#include "veridem/precision.hpp"

#include <array>
#include <cstddef>
#include <string>

namespace veridem {

enum class ModuliRoute { probe, hessian };

struct ModuliRequest {
  // Either a saved state (a run file and one of its stages; empty: the last) ...
  std::string state_file, stage;
  // ... or a lattice: "fcc", "bcc", "hcp" or "sc" of spheres of radius 1 mm (paper's k, gamma, gamma_b
  // and density), each contact overlapping by overlap * 2 R, then pre-strained by the
  // pure-shear box strain -prestrain (1, 0, -1) (lattice/lattice.hpp).
  std::string lattice, overlap = "0.01", prestrain = "0";
  int cells = 3;                   // lattice cubes (hcp: orthorhombic cells a x sqrt3 a x c) per edge
  Precision precision = Precision::double_;  // lattices only; a state is measured in its file's precision
  ModuliRoute route = ModuliRoute::probe;
  bool ldlt_only = false;  // Hessian route: solve by the full-precision LDL^T alone (moduli/stiffness_solve.hpp)
  std::string amplitude, unbalanced_force, max_duration;  // empty: the scene's [probes] (or its defaults)
  std::string relaxation;                                 // "damped" or "fire"; empty: the scene's (default damped)
};

struct ModuliReport {
  std::string source, precision, route;
  double k_star = 0;                  // [Pa]; B, A1, A2, G below are divided by it
  double seconds = 0;                 // wall time of the route (relaxations or assembly and solve)
  double B = 0, A1 = 0, A2 = 0, G = 0;
  std::size_t particles = 0, contacts = 0;
  // probe route
  double amplitude = 0, unbalanced_force = 0;
  bool relaxed = true;
  std::array<std::size_t, 2> opened{}, closed{};        // volumetric, deviatoric
  std::string relaxation;                               // the method: damped or fire
  std::array<std::size_t, 3> relaxation_steps{};        // base, volumetric, deviatoric
  // Hessian route
  std::size_t rattlers = 0, unstable_modes = 0;  // unstable: negative eigenvalues of the Hessian (not a stable state)
  double residual = 0;
  std::string solver;  // cholmod, refined (double factor, refined in the run's precision) or ldlt
};

// Throws std::invalid_argument for a bad request and std::runtime_error for
// an unreadable file.
ModuliReport measure_moduli(const ModuliRequest& request);

template <class T> ModuliReport measure_moduli_in(const ModuliRequest& request);

}  // namespace veridem
