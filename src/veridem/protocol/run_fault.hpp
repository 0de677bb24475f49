// A run stopped by its guard (protocol/run_guard.hpp): the message, and the
// records to dump -- the stages completed, then the stopped stage up to the
// faulty step (its final_state is the state at that step).
#pragma once

#include "veridem/records/stage_record.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace veridem {

template <class T> class RunFault : public std::runtime_error {
 public:
  RunFault(const std::string& message, StageRecord<T> stopped) : std::runtime_error(message), records{std::move(stopped)} {}
  std::vector<StageRecord<T>> records;
  T dt = 0, k_star = 0;  // set by run_stages (protocol/run_stages.hpp)
};

// Where the dump of a stopped run goes: OUT.h5 -> OUT.fault.h5, or
// OUT.fault-2.h5, -3, ... if that exists, so nothing saved is overwritten.
inline std::string fault_dump_path(const std::string& output) {
  std::filesystem::path stem = output;
  stem.replace_extension();
  for (int n = 1;; ++n) {
    const std::string path = stem.string() + (n == 1 ? ".fault" : ".fault-" + std::to_string(n)) + ".h5";
    if (!std::filesystem::exists(path)) return path;
  }
}

}  // namespace veridem
