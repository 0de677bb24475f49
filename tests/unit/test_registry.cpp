// The scene's effect names select exactly the model that has those effects.
#include "veridem/contact/law_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <type_traits>

namespace veridem {
namespace test_registry {

template <class M> struct Traits;
template <class End, class... E, class... B> struct Traits<Model<ContactLaw<End, E...>, B...>> {
  static constexpr bool dashpot = (std::is_same_v<E, NormalDashpot> || ...);
  static constexpr bool background = (std::is_same_v<B, BackgroundDissipation> || ...);
  static constexpr bool force_end = std::is_same_v<End, EndAtZeroForce>;
  static constexpr bool hertz = (std::is_same_v<E, HertzSpring> || ...);
};

struct Case {
  std::vector<std::string> effects;
  const char* end;
  bool dashpot, background, force_end, hertz = false;
};

TEST(Registry, SelectsTheModelWithExactlyTheNamedEffects) {
  const Case cases[] = {
      {{"linear_spring"}, "overlap", false, false, false},
      {{"linear_spring", "normal_dashpot"}, "overlap", true, false, false},
      {{"normal_dashpot", "linear_spring"}, "force", true, false, true},
      {{"linear_spring", "background_dissipation"}, "overlap", false, true, false},
      {{"linear_spring", "normal_dashpot", "background_dissipation"}, "overlap", true, true, false},
      {{"background_dissipation", "normal_dashpot", "linear_spring"}, "force", true, true, true},
      {{"hertz_spring"}, "overlap", false, false, false, true},
      {{"hertz_spring", "normal_dashpot"}, "overlap", true, false, false, true},
      {{"normal_dashpot", "hertz_spring"}, "force", true, false, true, true},
      {{"hertz_spring", "background_dissipation"}, "overlap", false, true, false, true},
      {{"hertz_spring", "normal_dashpot", "background_dissipation"}, "overlap", true, true, false, true},
      {{"background_dissipation", "normal_dashpot", "hertz_spring"}, "force", true, true, true, true},
  };
  std::vector<std::size_t> seen;
  for (const Case& c : cases) {
    const ModelChoice choice = select_model(c.effects, c.end);
    ASSERT_TRUE(choice.error.empty()) << choice.error;
    with_model(choice.index, [&]<class M>() {
      EXPECT_EQ(Traits<M>::dashpot, c.dashpot);
      EXPECT_EQ(Traits<M>::background, c.background);
      EXPECT_EQ(Traits<M>::force_end, c.force_end);
      EXPECT_EQ(Traits<M>::hertz, c.hertz);
    });
    seen.push_back(choice.index);
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::unique(seen.begin(), seen.end()), seen.end()) << "two effect sets share a model";
  EXPECT_EQ(seen.size(), Registry::size);
}

TEST(Registry, RefusesIncompatibleSets) {
  EXPECT_FALSE(select_model({"normal_dashpot"}, "overlap").error.empty());
  EXPECT_FALSE(select_model({"linear_spring"}, "force").error.empty());
  EXPECT_FALSE(select_model({"linear_spring", "hertz_spring"}, "overlap").error.empty()) << "two springs";
  EXPECT_FALSE(select_model({"background_dissipation"}, "overlap").error.empty()) << "no spring";
}

// The list of effects is the only list: every listed effect is a scene name.
TEST(Registry, EveryListedEffectIsASceneName) {
  EXPECT_EQ(effect_names.size(), Effects::size);
  for (std::string_view name : {"linear_spring", "hertz_spring", "normal_dashpot", "background_dissipation"})
    EXPECT_NE(std::find(effect_names.begin(), effect_names.end(), name), effect_names.end()) << name;
}

}  // namespace test_registry
}  // namespace veridem
