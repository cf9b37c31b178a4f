// A step of the solver allocates no memory once its arrays have their sizes (issue: no
// allocation in the step loop): the low-velocity impact (examples/lv_impact.toml, 4,800
// particles, its own power diagram, void, strength) is stepped until every work array has
// grown to its size, then stepped on, and the heap allocations of the steps that convect the
// mesh (between rebuilds) are counted: there must be none. A rebuild may allocate (CGAL's
// triangulation grows its pools as points come and go), so those steps are counted apart and
// only reported. Every operator new of the program is counted (the counter below replaces the
// global one); under AddressSanitizer, which brings its own, the test is not built.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "tessera/setup/deck.hpp"
#include "tessera/solver/simulation.hpp"

#if !defined(__SANITIZE_ADDRESS__)

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size > 0 ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace tessera {
namespace {

TEST(StepAllocations, StepsBetweenRebuildsAllocateNothing) {
  const Problem problem =
      load_deck(TESSERA_SOURCE_DIR "/examples/lv_impact.toml", {"run.mesh_rebuild_every=3"});
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  for (int k = 0; k < 60; ++k) sim.step(1e30);  // every array at its size
  long convecting_steps = 0, convecting_allocations = 0, rebuild_steps = 0, rebuild_allocations = 0;
  for (int k = 0; k < 60; ++k) {
    const long rebuilds_before = sim.rebuild_count();
    const long before = g_allocations.load();
    sim.step(1e30);
    const long allocations = g_allocations.load() - before;
    if (sim.rebuild_count() == rebuilds_before) {
      ++convecting_steps;
      convecting_allocations += allocations;
    } else {
      ++rebuild_steps;
      rebuild_allocations += allocations;
    }
  }
  std::printf("%ld steps convecting the mesh: %ld allocations; %ld steps with a rebuild: %ld "
              "allocations\n",
              convecting_steps, convecting_allocations, rebuild_steps, rebuild_allocations);
  ASSERT_GT(convecting_steps, 20);
  EXPECT_EQ(convecting_allocations, 0);
}

}  // namespace
}  // namespace tessera

#endif
