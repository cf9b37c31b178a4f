#pragma once
// A fingerprint of what a run simulates, kept in its checkpoints, so that a restart with a
// different deck (or different overrides) is an error rather than a silent mixture: the
// domain and its boundaries, the materials' names, the run's inflows and the initial
// particles. What may change between a run and its continuation (the end time, the CFL
// number, the output schedule) is not in it.
#include <cstdint>

#include "tessera/problem/problem.hpp"

namespace tessera {

std::uint64_t problem_fingerprint(const Problem& problem);

}  // namespace tessera
