// What a run records per stage, and per probe of a shear stage: the types
// the stage runner (protocol/stages.hpp) fills and the run writer
// (io/run_writer.hpp) stores.  Plain data, below both.
#pragma once

#include "veridem/moduli/probe.hpp"
#include "veridem/observables/snapshot.hpp"

#include <string>
#include <vector>

namespace veridem {

// One probe along a shear path: where, the relaxed state it started from,
// what the strain steps measured, and the Hessian route's tangent moduli of
// the same relaxed state (NaN, with the reason, where it has no rigid network).
template <class T> struct ProbeRecord {
  T strain_dev;            // eps_dev (eq. 1) of the path when the probe was taken
  Snapshot<T> base;        // observables of the relaxed base state
  ProbeResult<T> result;
  Moduli<T> hessian;
  std::string hessian_error;  // empty when the Hessian route succeeded
};

template <class T> struct StageRecord {
  std::string name;                 // "1_compress", ...
  std::vector<Snapshot<T>> series;  // sampled every output.sample_every steps, plus first and last
  System<T> final_state;
  std::size_t steps = 0;
  std::string outcome;              // how the stage ended, in words
  std::vector<ProbeRecord<T>> probes;  // shear stages with probe_every
};

// Where an interrupted stage continues (protocol/checkpoint.hpp): its record
// so far, after step `step` of `planned_steps` and that step's sampling.
template <class T> struct StageResume {
  StageRecord<T> record;
  std::size_t step = 0, planned_steps = 0;
};

}  // namespace veridem
