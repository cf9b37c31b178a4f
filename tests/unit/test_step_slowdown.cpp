// The warning when the stable step falls far below the run's largest (run/step_slowdown.hpp):
// once when the CFL step falls below 1 % of the largest, not again until it has come back
// above 10 %.
#include <gtest/gtest.h>

#include "tessera/run/step_slowdown.hpp"

namespace tessera {
namespace {

TEST(StepSlowdown, WarnsOncePerSlowdown) {
  StepSlowdownWatch watch;
  const double largest = 1e-6;
  EXPECT_FALSE(watch.starts_slowdown(0.0, 0.0)) << "no step yet";
  EXPECT_FALSE(watch.starts_slowdown(1e-6, largest));
  EXPECT_FALSE(watch.starts_slowdown(2e-8, largest)) << "2 % of the largest: not yet";
  EXPECT_TRUE(watch.starts_slowdown(9e-9, largest)) << "below 1 %: the slowdown starts";
  EXPECT_FALSE(watch.starts_slowdown(5e-9, largest)) << "the same slowdown";
  EXPECT_FALSE(watch.starts_slowdown(5e-8, largest)) << "5 %: not yet recovered";
  EXPECT_FALSE(watch.starts_slowdown(9e-9, largest)) << "still the same slowdown";
  EXPECT_FALSE(watch.starts_slowdown(2e-7, largest)) << "20 %: recovered";
  EXPECT_TRUE(watch.starts_slowdown(8e-9, largest)) << "a second slowdown";
}

}  // namespace
}  // namespace tessera
