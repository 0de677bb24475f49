// The time-integration schemes a scene may choose ([integrator] scheme,
// docs/scenes.md); docs/accuracy-cost.md says what each buys and costs.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace veridem {

enum class Scheme {
  velocity_verlet,  // integrate/velocity_verlet.hpp, LAMMPS's: one force evaluation per step, e first order in dt
  rk4_events,       // integrate/event_rk4.hpp: classical RK4, steps split at contact events; fourth order
};

inline constexpr std::array<std::string_view, 2> scheme_names{"velocity_verlet", "rk4_events"};

inline std::string_view scheme_name(Scheme s) { return scheme_names[static_cast<std::size_t>(s)]; }

inline std::optional<Scheme> scheme_named(std::string_view name) {
  for (std::size_t i = 0; i < scheme_names.size(); ++i)
    if (scheme_names[i] == name) return static_cast<Scheme>(i);
  return std::nullopt;
}

}  // namespace veridem
