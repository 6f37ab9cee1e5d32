#include <gtest/gtest.h>

#include "scene/step_pipeline.hpp"

namespace mhdem::scene {
namespace {

using Passes = std::vector<std::string>;

TEST(StepPipeline, ContainsExactlyTheDeclaredEffects) {
  Effects e;
  EXPECT_EQ(build_pipeline(e).passes,
            (Passes{"integrate_first_half", "neighbour_update", "contact_forces", "gather_forces",
                    "wall_forces", "integrate_second_half"}));
  e.rolling_resistance = true;
  e.viscous_damping = true;
  EXPECT_EQ(
      build_pipeline(e).passes,
      (Passes{"integrate_first_half", "neighbour_update", "contact_forces", "rolling_resistance",
              "viscous_damping", "gather_forces", "wall_forces", "integrate_second_half"}));
  e.bonds = true;
  EXPECT_EQ(build_pipeline(e).passes,
            (Passes{"integrate_first_half", "neighbour_update", "contact_forces",
                    "rolling_resistance", "viscous_damping", "bond_forces", "gather_forces",
                    "wall_forces", "bond_breakage", "integrate_second_half"}));
}

TEST(StepPipeline, PicksOneKernelPerEffectCombination) {
  Effects a, b;
  b.viscous_damping = true;
  EXPECT_NE(build_pipeline(a).pair_kernel, build_pipeline(b).pair_kernel);
  EXPECT_NE(build_pipeline(a).wall_kernel, build_pipeline(b).wall_kernel);
  b.rolling_resistance = true;
  EXPECT_EQ(build_pipeline(b).pair_kernel, (&contact::pair_forces<true, true, false>));
  EXPECT_EQ(build_pipeline(b).bond_kernel, nullptr); // no bond pass unless declared
  b.bonds = true;
  EXPECT_EQ(build_pipeline(b).pair_kernel, (&contact::pair_forces<true, true, true>));
  EXPECT_EQ(build_pipeline(b).bond_kernel, (&contact::bonded_pair_forces<true, true>));
}

} // namespace
} // namespace mhdem::scene
