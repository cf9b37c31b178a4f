#pragma once
// The columns of history.csv after the conserved totals (docs/outputs.md): plastic_work,
// max_volume_error_surface, then kinetic_energy_<name> and internal_energy_<name> for each
// material used for matter (they add up to the totals), then kinetic_energy_void and
// internal_energy_void when the problem has void (not in the totals, section 3.5), then for
// each outflow side what has left through it since the start: mass_out_<side>,
// momentum_x_out_<side>, momentum_y_out_<side>, energy_out_<side> (solver/boundary_flow.hpp;
// the totals plus these are conserved).
#include <cstddef>
#include <string>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/diagnostics/material_energies.hpp"
#include "tessera/io/history.hpp"
#include "tessera/material/material.hpp"
#include "tessera/core/domain.hpp"
#include "tessera/solver/boundary_flow.hpp"
#include "tessera/solver/inflow_spec.hpp"

namespace tessera {

class HistoryColumns {
 public:
  // Throws InputError when a material's name cannot head a CSV column or a material used for
  // matter is named "void" (its columns would be the void's).
  HistoryColumns(const MaterialTable& materials, const Particles& initial,
                 const std::vector<InflowSpec>& inflow, const Domain& domain);

  const std::vector<std::string>& names() const { return names_; }

  // Sets the values of `row.extra` (given these names at the first call, reused after) from
  // the state; after the first call it allocates nothing.
  void fill(HistoryRow& row, const Particles& particles, double plastic_work,
            double max_volume_error_surface, const BoundaryFlow& flow);

 private:
  std::vector<std::string> names_;
  std::vector<std::size_t> matter_;  // the materials with columns, in deck order
  bool has_void_ = false;
  std::vector<Side> outflow_sides_;
  MaterialEnergies energies_;
};

}  // namespace tessera
