#pragma once
// What each index of [0, n) contributes, gathered into one array in index order, in threads:
// each thread counts its share of the range, the shares' offsets follow by a prefix sum, and
// each thread writes its share at its offset. The result is the serial loop's, whatever the
// number of threads.
#include <omp.h>

#include <vector>

namespace tessera {

// out becomes the items of index 0, then of index 1, ...: count(i) items of index i, written
// by emit(i, first) to first[0 .. count(i)). `share_start` is scratch (kept to reuse its
// memory); count and emit must be safe to call from threads.
template <class T, class Count, class Emit>
void gather_in_order(long n, std::vector<T>& out, std::vector<long>& share_start, Count count,
                     Emit emit) {
  const int threads = omp_get_max_threads();
  share_start.assign(static_cast<std::size_t>(threads) + 1, 0);
#pragma omp parallel num_threads(threads)
  {
    const int r = omp_get_thread_num(), shares = omp_get_num_threads();
    const long begin = n * r / shares, end = n * (r + 1) / shares;
    long items = 0;
    for (long i = begin; i < end; ++i) items += count(i);
    share_start[r + 1] = items;
#pragma omp barrier
#pragma omp single
    {
      for (int q = 0; q < shares; ++q) share_start[q + 1] += share_start[q];
      out.resize(static_cast<std::size_t>(share_start[shares]));
    }
    T* at = out.data() + share_start[r];
    for (long i = begin; i < end; ++i) {
      const long c = count(i);
      if (c > 0) emit(i, at);
      at += c;
    }
  }
}

}  // namespace tessera
