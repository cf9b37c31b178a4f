#pragma once
// Items 0 .. n-1 sorted into rows by a key (a stable counting sort), in threads: each thread
// counts the keys of its share of the items, each row's count is split among the shares in
// their order, and each thread writes its share's items where its part of each row begins. The
// result is the serial sort's, whatever the number of threads.
#include <omp.h>

#include <algorithm>
#include <vector>

namespace tessera {

// Row r holds items[offset[r] .. offset[r + 1]), ascending; row_of(e) in [0, n_rows) is item
// e's row. `counts` is scratch (kept to reuse its memory); row_of must be safe to call from
// threads.
template <class RowOf>
void sort_into_rows(long n_rows, long n, RowOf row_of, std::vector<int>& offset,
                    std::vector<int>& items, std::vector<int>& counts) {
  const int threads = omp_get_max_threads();
  offset.resize(static_cast<std::size_t>(n_rows) + 1);
  counts.resize(static_cast<std::size_t>(threads) * static_cast<std::size_t>(n_rows));
  items.resize(static_cast<std::size_t>(n));
#pragma omp parallel num_threads(threads)
  {
    const int r = omp_get_thread_num(), shares = omp_get_num_threads();
    const long begin = n * r / shares, end = n * (r + 1) / shares;
    int* share_count = counts.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(n_rows);
    std::fill(share_count, share_count + n_rows, 0);
    for (long e = begin; e < end; ++e) ++share_count[row_of(e)];
#pragma omp barrier
    // Each share's start within each row; the rows' sizes.
#pragma omp for schedule(static)
    for (long row = 0; row < n_rows; ++row) {
      int running = 0;
      for (int q = 0; q < shares; ++q) {
        int& c = counts[static_cast<std::size_t>(q) * static_cast<std::size_t>(n_rows) + row];
        const int here = c;
        c = running;
        running += here;
      }
      offset[row + 1] = running;
    }
#pragma omp single
    {
      offset[0] = 0;
      for (long row = 0; row < n_rows; ++row) offset[row + 1] += offset[row];
    }
    for (long e = begin; e < end; ++e) {
      const long row = row_of(e);
      items[offset[row] + share_count[row]++] = static_cast<int>(e);
    }
  }
}

}  // namespace tessera
