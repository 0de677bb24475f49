// A progress line on stderr (stage, step, simulated time, ETA), shown only
// once a run has taken more than two seconds and refreshed once a second.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace veridem {

class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), run_start_(Clock::now()) {}
  void begin_stage(std::string name, std::size_t planned_steps);
  void update(std::size_t step, double simulated_time);
  void end_stage();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  Clock::time_point run_start_, stage_start_, last_print_;
  std::string stage_;
  std::size_t planned_ = 0;
  bool printed_ = false;
};

}  // namespace veridem
