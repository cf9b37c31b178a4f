#include "tessera/io/history_columns.hpp"

#include <fmt/format.h>

#include "tessera/core/error.hpp"

namespace tessera {

namespace {

constexpr const char* kVoidName = "void";

void check_column_name(const std::string& name) {
  if (name.find_first_of(",\"\n\r") != std::string::npos)
    throw InputError(fmt::format(
        "material '{}': a name with a comma, quote or newline cannot head history.csv's "
        "energy columns: rename the material",
        name));
}

}  // namespace

HistoryColumns::HistoryColumns(const MaterialTable& materials, const Particles& initial,
                               const std::vector<InflowSpec>& inflow, const Domain& domain)
    : has_void_(problem_has_void(initial, inflow)), energies_(materials.size()) {
  names_ = {"plastic_work", "max_volume_error_surface"};
  const std::vector<std::uint8_t> matter = materials_with_matter(initial, materials.size(), inflow);
  for (std::size_t m = 0; m < materials.size(); ++m) {
    if (!matter[m]) continue;
    const std::string& name = materials[m].name;
    check_column_name(name);
    if (has_void_ && name == kVoidName)
      throw InputError(fmt::format(
          "material '{}' makes non-void particles, but history.csv's columns "
          "kinetic_energy_void and internal_energy_void are the void particles': rename the "
          "material",
          name));
    matter_.push_back(m);
    names_.push_back("kinetic_energy_" + name);
    names_.push_back("internal_energy_" + name);
  }
  if (has_void_) {
    names_.push_back(fmt::format("kinetic_energy_{}", kVoidName));
    names_.push_back(fmt::format("internal_energy_{}", kVoidName));
  }
  for (const Side side : kSides) {
    if (domain.kind(side) != BoundaryKind::outflow) continue;
    outflow_sides_.push_back(side);
    for (const char* quantity : {"mass", "momentum_x", "momentum_y", "energy"})
      names_.push_back(fmt::format("{}_out_{}", quantity, side_name(side)));
  }
}

void HistoryColumns::fill(HistoryRow& row, const Particles& particles, double plastic_work,
                          double max_volume_error_surface, const BoundaryFlow& flow) {
  if (row.extra.size() != names_.size()) {
    row.extra.clear();
    for (const std::string& name : names_) row.extra.push_back({name, 0.0});
  }
  energies_.compute(particles);
  std::size_t k = 0;
  row.extra[k++].value = plastic_work;
  row.extra[k++].value = max_volume_error_surface;
  for (std::size_t m : matter_) {
    row.extra[k++].value = energies_.material(m).kinetic;
    row.extra[k++].value = energies_.material(m).internal;
  }
  if (has_void_) {
    row.extra[k++].value = energies_.void_particles().kinetic;
    row.extra[k++].value = energies_.void_particles().internal;
  }
  for (const Side side : outflow_sides_) {
    const int s = static_cast<int>(side);
    row.extra[k++].value = flow.mass[s];
    row.extra[k++].value = flow.momentum_x[s];
    row.extra[k++].value = flow.momentum_y[s];
    row.extra[k++].value = flow.energy[s];
  }
}

}  // namespace tessera
