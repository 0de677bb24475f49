// What the library compiles once per precision, in app/run_<precision>.cpp,
// that depends on the contact law: the precision-generic entry points, where
// a run starts and its stages (for every model of the registry), and the
// models other files use by name (protocol/compiled_models.hpp).  The rest
// is app/model_free_instances.hpp.  One list for the five files, so that a
// new entry cannot be missing from one precision (docs/building.md).
#pragma once

#include "veridem/app/collide_impl.hpp"
#include "veridem/app/measure_impl.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/run_scene_impl.hpp"

// Each VERIDEM_* macro is defined, with its `extern` declarations, in the
// header that declares it.
#define VERIDEM_LIBRARY_IN(T)                                           \
  template RunSummary run_scene_in<T>(const Scene&, const RunOptions&); \
  template CollideResult collide_in<T>(const CollideInput&);            \
  template ModuliReport measure_moduli_in<T>(const ModuliRequest&);     \
  VERIDEM_STARTING_POINT(, T)                                           \
  VERIDEM_RUN_STAGES(, T)                                               \
  VERIDEM_MODELS_IN(, T)
