#include "veridem/protocol/progress.hpp"

#include <cstdio>

namespace veridem {

void Progress::begin_stage(std::string name, std::size_t planned_steps) {
  stage_ = std::move(name);
  planned_ = planned_steps;
  stage_start_ = Clock::now();
}

void Progress::update(std::size_t step, double simulated_time) {
  if (!enabled_ || (step & 255) != 0) return;  // look at the clock every 256 steps only
  const auto now = Clock::now();
  const double since_start = std::chrono::duration<double>(now - run_start_).count();
  if (since_start < 2 || (printed_ && std::chrono::duration<double>(now - last_print_).count() < 1)) return;
  const double in_stage = std::chrono::duration<double>(now - stage_start_).count();
  const double eta = step ? in_stage / double(step) * double(planned_ - std::min(step, planned_)) : 0;
  std::fprintf(stderr, "\r%-10s step %zu/%zu  t = %.6e s  ETA %.0f s   ", stage_.c_str(), step, planned_, simulated_time, eta);
  std::fflush(stderr);
  printed_ = true;
  last_print_ = now;
}

void Progress::end_stage() {
  if (printed_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace veridem
