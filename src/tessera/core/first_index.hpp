#pragma once
// The lowest index in [0, n) at which a condition holds, searched in threads: the same index
// whatever their number (a min reduction), so that error messages name the same particle.
#include <algorithm>

namespace tessera {

// The lowest i in [0, n) with holds(i), or n when there is none.
template <class Condition>
long first_index_where(long n, Condition holds) {
  long first = n;
#pragma omp parallel for schedule(guided) reduction(min : first)
  for (long i = 0; i < n; ++i)
    if (holds(i)) first = std::min(first, i);
  return first;
}

}  // namespace tessera
