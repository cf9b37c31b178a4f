// Every loop of the step runs in threads, and the answer must not depend on how many: each
// loop writes only its own element, and its reductions (min, max, and, or) do not depend on the
// order. The loops hand out their work in chunks on demand (schedule(guided): the void cells
// cost little and sit together, so equal shares of the index range are unequal shares of the
// work), so which thread does what changes from run to run; the results must not. Here on the
// paper's impacts, whose steps use every phase: strength, the welded interface, kinematic void
// with its removals and additions, void inflow, mesh repair and rebuilds.
#include <gtest/gtest.h>
#include <omp.h>

#include <string>
#include <vector>

#include "tessera/setup/deck.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

Particles run_steps(const std::string& deck, int threads, int steps) {
  omp_set_num_threads(threads);
  const Problem problem = load_deck(std::string(TESSERA_SOURCE_DIR) + "/examples/" + deck, {});
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  for (int s = 0; s < steps; ++s) sim.step(1e30);
  omp_set_num_threads(1);
  return sim.particles();
}

// Every array of doubles (kParticleArrays), the ids and the void flags, bit for bit.
void expect_bitwise_equal(const Particles& one, const Particles& two) {
  ASSERT_EQ(one.size(), two.size());
  for (const ParticleArray& array : kParticleArrays)
    for (std::size_t i = 0; i < one.size(); ++i)
      ASSERT_EQ((one.*array.member)[i], (two.*array.member)[i]) << array.name << " of particle " << i;
  EXPECT_EQ(one.id, two.id);
  EXPECT_EQ(one.is_void, two.is_void);
}

class ThreadCountOnTheImpacts : public ::testing::TestWithParam<std::string> {};

TEST_P(ThreadCountOnTheImpacts, OneTwoAndThreeThreadsGiveTheSameBits) {
  constexpr int kSteps = 60;
  const Particles one = run_steps(GetParam(), 1, kSteps);
  expect_bitwise_equal(one, run_steps(GetParam(), 2, kSteps));
  expect_bitwise_equal(one, run_steps(GetParam(), 3, kSteps));
}

// The low-velocity impact at its coarsest (4,800 particles, rebuilt every step); the
// high-velocity one at full resolution (36,275 particles, void inflow at the left wall).
INSTANTIATE_TEST_SUITE_P(Decks, ThreadCountOnTheImpacts,
                         ::testing::Values("lv_impact.toml", "hv_impact_al.toml"),
                         [](const auto& info) {
                           return info.param == "lv_impact.toml" ? std::string("lv_impact")
                                                                 : std::string("hv_impact_al");
                         });

}  // namespace
}  // namespace tessera
