// core/sort_into_rows.hpp: a stable counting sort in threads must give the serial sort's rows
// (each ascending) on any number of threads, with empty rows, one row, and fewer items than
// threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "tessera/core/sort_into_rows.hpp"

namespace tessera {
namespace {

TEST(SortIntoRows, GivesTheSerialStableSortOnAnyNumberOfThreads) {
  std::vector<int> offset, items, counts;
  for (const long n_rows : {1L, 7L, 1000L}) {
    for (const long n : {0L, 1L, 3L, 5000L, 100003L}) {
      const auto row_of = [&](long e) { return (e * 7919 + e / 3) % n_rows; };
      // The serial sort: rows in order, each row's items ascending.
      std::vector<int> expected_offset(n_rows + 1, 0), expected_items;
      for (long row = 0; row < n_rows; ++row) {
        for (long e = 0; e < n; ++e)
          if (row_of(e) == row) expected_items.push_back(static_cast<int>(e));
        expected_offset[row + 1] = static_cast<int>(expected_items.size());
      }
      for (const int threads : {1, 2, 3, 5}) {
        omp_set_num_threads(threads);
        sort_into_rows(n_rows, n, row_of, offset, items, counts);
        EXPECT_EQ(offset, expected_offset) << n << " items in " << n_rows << " rows, " << threads << " threads";
        EXPECT_EQ(items, expected_items) << n << " items in " << n_rows << " rows, " << threads << " threads";
      }
    }
  }
  omp_set_num_threads(1);
}

}  // namespace
}  // namespace tessera
