// core/gather_in_order.hpp: what each index contributes, gathered in index order in threads,
// must be the serial loop's on any number of threads, with indices contributing nothing, one
// item or several, and with fewer indices than threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "tessera/core/gather_in_order.hpp"

namespace tessera {
namespace {

// Index i contributes i % 4 items, i * 10 + j for j = 0 .. i % 4 - 1 (none when i % 4 == 0).
std::vector<long> serial_items(long n) {
  std::vector<long> items;
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < i % 4; ++j) items.push_back(10 * i + j);
  return items;
}

TEST(GatherInOrder, GivesTheSerialOrderOnAnyNumberOfThreads) {
  std::vector<long> out, scratch;
  for (const long n : {0L, 1L, 2L, 7L, 1000L, 100003L}) {
    for (const int threads : {1, 2, 3, 5}) {
      omp_set_num_threads(threads);
      gather_in_order(
          n, out, scratch, [](long i) { return i % 4; },
          [](long i, long* at) {
            for (long j = 0; j < i % 4; ++j) at[j] = 10 * i + j;
          });
      EXPECT_EQ(out, serial_items(n)) << n << " indices on " << threads << " threads";
    }
  }
  omp_set_num_threads(1);
}

}  // namespace
}  // namespace tessera
