#include "veridem/contact/law_registry.hpp"

#include <algorithm>

namespace veridem {

namespace {
// Appends "'a', 'b'", the names of the effects with role R, to a message.
template <EffectRole R> void append_names_with_role(std::string& message) {
  bool first = true;
  [&]<class... E>(TypeList<E...>) {
    ((message += first ? "'" : ", '", message += E::name, message += "'", first = false), ...);
  }(WithRole<R, Effects>{});
}

template <EffectRole R> std::size_t count_with_role(const std::vector<std::string>& effects) {
  std::size_t n = 0;
  [&]<class... E>(TypeList<E...>) {
    ((n += std::count(effects.begin(), effects.end(), E::name)), ...);
  }(WithRole<R, Effects>{});
  return n;
}
}  // namespace

ModelChoice select_model(const std::vector<std::string>& effects, std::string_view contact_end) {
  if (count_with_role<EffectRole::spring>(effects) != 1) {
    std::string why = "a model needs exactly one spring (";
    append_names_with_role<EffectRole::spring>(why);
    return {0, why + ")"};
  }
  if (contact_end == EndAtZeroForce::name && count_with_role<EffectRole::damper>(effects) == 0) {
    std::string why = "contact_end = \"force\" only differs from \"overlap\" with a damper (";
    append_names_with_role<EffectRole::damper>(why);
    return {0, why + "; a spring alone is never tensile); remove it or add one"};
  }
  std::vector<std::string_view> wanted(effects.begin(), effects.end());
  std::sort(wanted.begin(), wanted.end());
  std::size_t index = 0;
  bool found = false;
  [&]<class... M>(TypeList<M...>) {
    std::size_t i = 0;
    auto match = [&]<class Candidate>() {
      std::vector<std::string_view> names = Candidate::effect_names();
      std::sort(names.begin(), names.end());
      if (!found && names == wanted && Candidate::contact_law::end_rule::name == contact_end) index = i, found = true;
      ++i;
    };
    (match.template operator()<M>(), ...);
  }(Registry{});
  if (!found) return {0, "no model has exactly these effects"};  // unreachable with the checks above
  return {index, ""};
}

}  // namespace veridem
