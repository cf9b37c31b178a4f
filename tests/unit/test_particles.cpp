// The particle arrays' bookkeeping (core/particles.hpp): removing flagged particles keeps the
// others' order and every field with them, and leaves particles past the flags alone.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "tessera/core/particles.hpp"

namespace tessera {
namespace {

Particles numbered_particles(int count) {
  Particles particles;
  for (int i = 0; i < count; ++i) {
    particles.add(1.0 * i, 2.0 * i, 3.0 * i, 4.0 * i, 5.0 + i, 6.0 + i, 7.0 + i, i % 3, i % 2 == 1);
    particles.id.back() = 100 + i;
    particles.deviatoric_xy.back() = -1.0 * i;
    particles.failed.back() = i == 4 ? 1 : 0;
  }
  return particles;
}

TEST(Particles, RemoveFlaggedClosesUpInOrderWithEveryField) {
  Particles particles = numbered_particles(6);
  const std::vector<std::uint8_t> leaves = {0, 1, 0, 1, 0, 0};
  EXPECT_EQ(particles.remove_flagged(leaves), 2u);
  ASSERT_EQ(particles.size(), 4u);
  const int survivors[] = {0, 2, 4, 5};
  for (std::size_t k = 0; k < 4; ++k) {
    const int i = survivors[k];
    EXPECT_EQ(particles.id[k], 100 + i);
    EXPECT_EQ(particles.x[k], 1.0 * i);
    EXPECT_EQ(particles.v[k], 4.0 * i);
    EXPECT_EQ(particles.internal_energy[k], 7.0 + i);
    EXPECT_EQ(particles.deviatoric_xy[k], -1.0 * i);
    EXPECT_EQ(particles.material[k], i % 3);
    EXPECT_EQ(particles.is_void[k], i % 2 == 1 ? 1 : 0);
    EXPECT_EQ(particles.failed[k], i == 4 ? 1 : 0);
  }
}

TEST(Particles, RemoveFlaggedKeepsParticlesPastTheFlags) {
  // Flags for the first four (the mesh's cells); two particles appended since stay.
  Particles particles = numbered_particles(6);
  const std::vector<std::uint8_t> leaves = {1, 0, 0, 1};
  EXPECT_EQ(particles.remove_flagged(leaves), 2u);
  ASSERT_EQ(particles.size(), 4u);
  EXPECT_EQ(particles.id, (std::vector<long>{101, 102, 104, 105}));
  EXPECT_EQ(particles.remove_flagged(std::vector<std::uint8_t>{}), 0u);
  EXPECT_EQ(particles.size(), 4u);
}

}  // namespace
}  // namespace tessera
