#include "veridem/contact/law_registry.hpp"

#include <algorithm>

namespace veridem {

ModelChoice select_model(const std::vector<std::string>& effects, std::string_view contact_end) {
  auto named = [&](std::string_view name) { return std::find(effects.begin(), effects.end(), name) != effects.end(); };
  const bool spring = named(LinearSpring::name);
  const bool dashpot = named(NormalDashpot::name);
  const bool background = named(BackgroundDissipation::name);
  if (!spring) return {0, "every model needs 'linear_spring' (the only repulsive contact effect)"};
  if (contact_end == EndAtZeroForce::name && !dashpot)
    return {0, "contact_end = \"force\" only differs from \"overlap\" with 'normal_dashpot' "
               "(a spring alone is never tensile); remove it or add the dashpot"};
  const std::size_t law = !dashpot ? 0 : (contact_end == EndAtZeroForce::name ? 2 : 1);
  return {law + (background ? 3 : 0), ""};
}

}  // namespace veridem
