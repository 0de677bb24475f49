// The part of the library that does not depend on the contact law, compiled
// once per precision in app/model_free_<precision>.cpp: the Hessian solver,
// the run writer, the state, golden-state and checkpoint readers, the stage
// runner, the cell list and its grid, the lattices, the collision system and
// the random placement.  None of these headers reaches an effect
// (contact/effects/, contact/effect_list.hpp), so an edit to an effect does
// not recompile them; scripts/check-layers fails if one starts to
// (docs/building.md, point 1).  app/library_instances.hpp is the rest.
#pragma once

#include "veridem/io/golden_state_reader.hpp"
#include "veridem/io/run_writer.hpp"
#include "veridem/io/state_reader.hpp"
#include "veridem/lattice/hcp_lattice.hpp"
#include "veridem/lattice/lattice.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/partition/cell_grid.hpp"
#include "veridem/partition/cell_list.hpp"
#include "veridem/protocol/checkpoint.hpp"
#include "veridem/protocol/collision_setup.hpp"
#include "veridem/protocol/initial_state.hpp"
#include "veridem/protocol/stages.hpp"

// Each VERIDEM_* macro is defined, with its `extern` declarations, in the
// header above that declares it.
#define VERIDEM_MODEL_FREE_IN(T) \
  VERIDEM_NETWORK_RESPONSE(, T)  \
  VERIDEM_WRITE_RUN(, T)         \
  VERIDEM_READ_STATE(, T)        \
  VERIDEM_READ_GOLDEN_STATE(, T) \
  VERIDEM_CHECKPOINT(, T)        \
  VERIDEM_STAGE_RUNNER(, T)      \
  VERIDEM_CELL_GRID(, T)         \
  VERIDEM_CELL_LIST(, T)         \
  VERIDEM_CUBIC_LATTICE(, T)     \
  VERIDEM_HCP_LATTICE(, T)       \
  VERIDEM_COLLISION_SYSTEM(, T)  \
  VERIDEM_RANDOMISE_POSITIONS(, T)
