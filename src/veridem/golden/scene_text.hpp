// The TOML scene text of a golden case (docs/scenes.md), written from the
// exact values the case holds, so that `veridem run` reproduces the case.
#pragma once

#include "veridem/golden/golden_case.hpp"

#include <string>

namespace veridem::golden {

// "[x, y, z]" with each double in its shortest exact decimal.
std::string toml_vector(const Vec3<double>& v);

// [effects] and [time_step] of a model with spring k, dashpot gamma (0:
// none), background gamma_b (0: none), the contact end, and dt in seconds.
std::string toml_model(const std::string& k, const std::string& gamma, const std::string& gamma_b,
                       const std::string& contact_end, double dt);

// The same for the Hertzian spring (hertz_spring, effective modulus E* in
// Pa), undamped: [effects] and [time_step] (a Hertz law has no fixed contact
// time, so dt is always given in seconds; docs/scenes.md).
std::string toml_hertz_model(const std::string& effective_modulus, const std::string& contact_end, double dt);

// [particles] with an explicit list and [box] edges, from a state.
std::string toml_particles(const System<double>& s, const std::string& density);

// [start] from the case's own state in golden/v1/<family>.h5 (relative to
// the repository root).
std::string toml_start(const std::string& family, const std::string& id);

}  // namespace veridem::golden
