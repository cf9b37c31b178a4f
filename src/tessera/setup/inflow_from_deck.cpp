#include "tessera/setup/inflow_from_deck.hpp"

#include <fmt/format.h>

#include <array>
#include <string_view>

#include "tessera/setup/materials_from_deck.hpp"

namespace tessera {

namespace {

constexpr std::array<std::string_view, 4> kWalls = {"x_min", "x_max", "y_min", "y_max"};

Side wall_of(const std::string& name) {
  if (name == "x_min") return Side::x_min;
  if (name == "x_max") return Side::x_max;
  return name == "y_min" ? Side::y_min : Side::y_max;
}

// The segment lies on its wall: within the box's extent along it.
void read_segment(TableReader& inflow, const Domain& domain, InflowSpec& spec) {
  const bool x_wall = spec.wall == Side::x_min || spec.wall == Side::x_max;
  const Vec2 segment = inflow.require_interval("from", "to");
  const double low = x_wall ? domain.y_min : domain.x_min;
  const double high = x_wall ? domain.y_max : domain.x_max;
  if (segment[0] < low || segment[1] > high)
    inflow.fail("to", fmt::format("the segment [{}, {}] must lie on the wall, {} in [{}, {}]",
                                  segment[0], segment[1], x_wall ? "y" : "x", low, high));
  spec.from = segment[0];
  spec.to = segment[1];
}

int read_material(TableReader& inflow, const MaterialTable& materials) {
  const auto index = find_material(materials, inflow.require_string("material"));
  if (!index) inflow.fail("material", "no [[material]] of this name");
  return *index;
}

InflowSpec read_inflow(TableReader& inflow, const MaterialTable& materials, const Domain& domain) {
  InflowSpec spec;
  spec.wall = wall_of(inflow.require_string_choice("wall", kWalls));
  if (domain.kind(spec.wall) != BoundaryKind::wall)
    inflow.fail("wall", fmt::format("an inflow enters through a wall, but [domain.boundaries] makes "
                                    "{} {}: make that side a \"wall\" or move the inflow",
                                    side_name(spec.wall),
                                    domain.kind(spec.wall) == BoundaryKind::outflow ? "an outflow" : "periodic"));
  read_segment(inflow, domain, spec);
  spec.speed = inflow.require_number("speed", Range::greater_than(0));
  spec.spacing = inflow.require_number("spacing", Range::greater_than(0));
  if (spec.spacing > spec.to - spec.from)
    inflow.fail("spacing", fmt::format("must not exceed the segment's length {}", spec.to - spec.from));
  spec.material = read_material(inflow, materials);
  spec.is_void = inflow.get_bool("void", false);
  if (spec.is_void && materials[spec.material].has_strength())
    inflow.fail("void", fmt::format("void particles carry no strength, but material '{}' has a "
                                    "[material.strength] table: give the void its own material",
                                    materials[spec.material].name));
  spec.density = inflow.require_number("density", Range::greater_than(0));
  spec.internal_energy = inflow.get_number("internal_energy", 0.0, Range::at_least(0));
  inflow.reject_unknown_keys();
  return spec;
}

}  // namespace

std::vector<InflowSpec> read_inflows(TableReader& deck, const MaterialTable& materials,
                                     const Domain& domain) {
  if (!deck.has("inflow")) return {};
  std::vector<InflowSpec> specs;
  for (TableReader& inflow : deck.require_array_of_tables("inflow"))
    specs.push_back(read_inflow(inflow, materials, domain));
  return specs;
}

}  // namespace tessera
