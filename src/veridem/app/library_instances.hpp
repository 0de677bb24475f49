// What the library compiles once per precision, in app/run_<precision>.cpp:
// the precision-generic entry points, and everything whose header declares
// it compiled once per precision (each VERIDEM_* macro below is defined, with
// its `extern` declarations, in that header; protocol/compiled_models.hpp for
// the models other files use by name).  One list for the five files, so that
// a new entry cannot be missing from one precision (docs/building.md).
#pragma once

#include "veridem/app/collide_impl.hpp"
#include "veridem/app/measure_impl.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/run_scene_impl.hpp"

#define VERIDEM_LIBRARY_IN(T)                                                  \
  template RunSummary run_scene_in<T>(const Scene&, const RunOptions&);        \
  template CollideResult collide_in<T>(const CollideInput&);                   \
  template ModuliReport measure_moduli_in<T>(const ModuliRequest&);            \
  VERIDEM_NETWORK_RESPONSE(, T)                                                \
  VERIDEM_WRITE_RUN(, T)                                                       \
  VERIDEM_READ_STATE(, T)                                                      \
  VERIDEM_READ_GOLDEN_STATE(, T)                                               \
  VERIDEM_CHECKPOINT(, T)                                                      \
  VERIDEM_STARTING_POINT(, T)                                                  \
  VERIDEM_RUN_STAGES(, T)                                                      \
  VERIDEM_STAGE_RUNNER(, T)                                                    \
  VERIDEM_CELL_GRID(, T)                                                       \
  VERIDEM_CELL_LIST(, T)                                                       \
  VERIDEM_CUBIC_LATTICE(, T)                                                   \
  VERIDEM_HCP_LATTICE(, T)                                                     \
  VERIDEM_COLLISION_SYSTEM(, T)                                                \
  VERIDEM_RANDOMISE_POSITIONS(, T)                                             \
  VERIDEM_MODELS_IN(, T)
