#include "veridem/protocol/run_inputs.hpp"

#include "veridem/io/golden_state_reader.hpp"
#include "veridem/io/state_reader.hpp"
#include "veridem/protocol/checkpoint.hpp"

namespace veridem {

std::string start_file(const Scene& scene) {
  if (!scene.start) return "";
  return scene.start->golden.empty() ? scene.start->file : scene.start->golden;
}

// The reads of starting_point: the state, and the dt and k* a run file holds.
void read_start(const Scene& scene) {
  if (!scene.start) return;
  with_precision(scene.precision, [&]<class T>() {
    if (!scene.start->golden.empty()) {
      read_golden_state<T>(scene.start->golden, scene.start->case_id);
      return;
    }
    const h5::InputFile run = open_run_file(scene.start->file);
    read_state<T>(run, scene.start->stage);
    run.read_string_attribute("/", "dt");
    run.read_float64_attribute("/", "k_star");
  });
}

void read_checkpoint_of(const Scene& scene, const std::string& checkpoint) {
  with_precision(scene.precision, [&]<class T>() { read_checkpoint<T>(checkpoint, scene); });
}

}  // namespace veridem
