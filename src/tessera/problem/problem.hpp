#pragma once
// Everything a deck describes: the initial particles, their materials, the domain, how to run
// and what to write. Produced by setup/deck.hpp, consumed by solver/ and io/.
#include <string>
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"
#include "tessera/problem/output_control.hpp"
#include "tessera/solver/run_control.hpp"

namespace tessera {

struct Problem {
  std::string name;  // the deck's file name without extension
  RunControl run;
  Domain domain;
  MaterialTable materials;
  Particles particles;  // pressure and sound speed already evaluated from the EOS
  // Per material, the mass the deck gives it: density x the area of its regions' share of space
  // (0 for void and for a material of no region). The first masses (density x first Voronoi
  // cell) are checked against it (run/run_problem.hpp, setup_warnings).
  std::vector<double> specified_mass;
  OutputControl output;
};

}  // namespace tessera
