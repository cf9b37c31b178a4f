#include "tessera/setup/regions_from_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "tessera/setup/materials_from_deck.hpp"
#include "tessera/setup/regions.hpp"

namespace tessera {

namespace {

constexpr std::array<std::string_view, 4> kShapes = {"rectangle", "circle", "annulus", "polygon"};
constexpr std::array<std::string_view, 4> kLattices = {"square", "hexagonal", "rings", "concentric"};
constexpr std::array<std::string_view, 6> kEdges = {"x_min", "x_max", "y_min", "y_max", "x_centre",
                                                   "y_centre"};
constexpr double kMaxJitter = 0.4;  // keeps every jittered point inside its lattice cell
constexpr double kMaxSpacingGrowth = 2.0;
constexpr double kMaxParticlesPerRegion = 5e7;  // about 6 GB of particle state

// u_r = u0 r0 / r about a centre: the incompressible radial flow of the shell collapse,
// eq. (55); inward for u0 < 0.
struct RadialVelocity {
  double u0, r0, centre_x, centre_y;
};

struct RegionState {
  int material = 0;
  double density = 0.0;          // [kg/m^3]
  double internal_energy = 0.0;  // [J/kg]
  Vec2 velocity{};               // [m/s], when uniform
  std::optional<RadialVelocity> radial_velocity;
  bool is_void = false;  // void particles (section 3.5): no strength, free surfaces at their faces
};

Shape read_shape(TableReader& region) {
  const std::string shape = region.require_string_choice("shape", kShapes);
  if (shape == "circle") {
    const Vec2 centre = region.require_vec2("centre");
    return Circle{centre[0], centre[1], region.require_number("radius", Range::greater_than(0))};
  }
  if (shape == "annulus") {
    const Vec2 centre = region.require_vec2("centre");
    const double inner = region.require_number("inner_radius", Range::at_least(0));
    const double outer = region.require_number("outer_radius", Range::greater_than(0));
    if (!(outer > inner))
      region.fail("outer_radius",
                  fmt::format("must be greater than {}.inner_radius = {}", region.key_path(), inner));
    return Annulus{centre[0], centre[1], inner, outer};
  }
  if (shape == "polygon") {
    Polygon polygon;
    for (const Vec2& v : region.require_vec2_list("vertices", 3)) polygon.vertices.push_back({v[0], v[1]});
    if (!is_simple(polygon))
      region.fail("vertices",
                  "must be a simple polygon: non-zero area, no repeated vertex, and no two edges "
                  "crossing or touching except consecutive ones at their shared vertex");
    return polygon;
  }
  const Vec2 x = region.require_interval("x_min", "x_max");
  const Vec2 y = region.require_interval("y_min", "y_max");
  return Rectangle{x[0], x[1], y[0], y[1]};
}

Lattice lattice_of(const std::string& name) {
  if (name == "hexagonal") return Lattice::hexagonal;
  if (name == "concentric") return Lattice::concentric;
  return name == "rings" ? Lattice::rings : Lattice::square;
}

BoxEdge edge_of(const std::string& name) {
  if (name == "x_min") return BoxEdge::x_min;
  if (name == "x_max") return BoxEdge::x_max;
  if (name == "x_centre") return BoxEdge::x_centre;
  if (name == "y_centre") return BoxEdge::y_centre;
  return name == "y_min" ? BoxEdge::y_min : BoxEdge::y_max;
}

// lattice = "rings": n_rings x n_per_ring on the region's annulus; the ring width is the spacing.
void read_rings(TableReader& region, RegionGeometry& geometry) {
  const auto* annulus = std::get_if<Annulus>(&geometry.shape);
  if (annulus == nullptr) region.fail("lattice", "needs shape = 'annulus'");
  geometry.rings.n_rings = static_cast<int>(region.get_integer("n_rings", 0, 1, 1000000));
  geometry.rings.n_per_ring = static_cast<int>(region.get_integer("n_per_ring", 0, 3, 100000000));
  if (geometry.rings.n_rings == 0) region.fail("n_rings", "lattice 'rings' needs n_rings");
  if (geometry.rings.n_per_ring == 0) region.fail("n_per_ring", "lattice 'rings' needs n_per_ring");
  geometry.rings.rotation = region.get_number("ring_rotation", 0.0, Range{0.0, 1.0, true, false});
  geometry.spacing = (annulus->outer_radius - annulus->inner_radius) / geometry.rings.n_rings;
}

// spacing_growth and grow_from: the graded square lattice, or (without grow_from) the
// concentric lattice graded radially outward.
void read_grading(TableReader& region, RegionGeometry& geometry) {
  if (!region.has("spacing_growth")) return;
  if (geometry.lattice != Lattice::square && geometry.lattice != Lattice::concentric)
    region.fail("spacing_growth", "needs lattice = 'square' (graded from an edge) or "
                                  "'concentric' (graded outward from the inner radius)");
  geometry.grading.growth =
      region.require_number("spacing_growth", Range::closed(1.0, kMaxSpacingGrowth));
  if (geometry.lattice == Lattice::concentric) {
    if (region.has("grow_from"))
      region.fail("grow_from", "a concentric lattice grows outward from its inner radius: remove "
                               "the key");
    return;
  }
  geometry.grading.from = edge_of(region.require_string_choice("grow_from", kEdges));
}

double estimated_particles(const RegionGeometry& geometry, const Domain& domain) {
  if (geometry.lattice == Lattice::rings)
    return static_cast<double>(geometry.rings.n_rings) * geometry.rings.n_per_ring;
  // Graded lattices are counted at their smallest spacing: an upper bound.
  const BoundingBox box = bounding_box(geometry.shape);
  const double width = std::min(box.x_max, domain.x_max) - std::max(box.x_min, domain.x_min);
  const double height = std::min(box.y_max, domain.y_max) - std::max(box.y_min, domain.y_min);
  return std::max(0.0, width) * std::max(0.0, height) /
         lattice_cell_area(geometry.lattice, geometry.spacing);
}

RegionGeometry read_geometry(TableReader& region, const Domain& domain) {
  RegionGeometry geometry;
  geometry.shape = read_shape(region);
  geometry.lattice = lattice_of(region.get_string_choice("lattice", "square", kLattices));
  if (geometry.lattice == Lattice::rings) {
    read_rings(region, geometry);
  } else {
    geometry.spacing = region.require_number("spacing", Range::greater_than(0));
    if (geometry.lattice == Lattice::concentric && !std::holds_alternative<Circle>(geometry.shape) &&
        !std::holds_alternative<Annulus>(geometry.shape))
      region.fail("lattice", "'concentric' fills a shape = 'circle' or 'annulus' with rings");
  }
  read_grading(region, geometry);
  geometry.jitter = region.get_number("jitter", 0.0, Range::closed(0, kMaxJitter));

  const double estimate = estimated_particles(geometry, domain);
  if (estimate > kMaxParticlesPerRegion)
    region.fail("spacing", fmt::format("would make about {:.3g} particles in this region (at most "
                                       "{:.3g}); use a larger spacing",
                                       estimate, kMaxParticlesPerRegion));
  return geometry;
}

double read_internal_energy(TableReader& region, const Material& material, double density) {
  const bool has_pressure = region.has("pressure");
  const bool has_internal_energy = region.has("internal_energy");
  if (has_pressure && has_internal_energy)
    region.fail("internal_energy", "give either pressure or internal_energy, not both");
  if (!has_pressure && !has_internal_energy)
    region.fail_table("missing pressure [Pa] or internal_energy [J/kg] (give exactly one)");
  if (has_internal_energy) return region.require_number("internal_energy", Range::at_least(0));

  const EquationOfState& eos = *material.eos;
  const double min_pressure = eos.min_pressure();
  const double pressure = region.require_number(
      "pressure", std::isfinite(min_pressure) ? Range::at_least(min_pressure) : Range::finite());
  const double internal_energy = eos.internal_energy_from_pressure(density, pressure);
  if (!(internal_energy >= 0.0))
    region.fail("pressure",
                fmt::format("gives a negative specific internal energy ({} J/kg) for material "
                            "'{}' at density {} kg/m^3",
                            internal_energy, material.name, density));
  if (!std::isfinite(internal_energy))
    region.fail("pressure",
                fmt::format("gives a specific internal energy of {} J/kg for material '{}' at "
                            "density {} kg/m^3, beyond what a double holds: lower the pressure",
                            internal_energy, material.name, density));
  return internal_energy;
}

int read_material_index(TableReader& region, const MaterialTable& materials) {
  const auto index = find_material(materials, region.require_string("material"));
  if (!index) {
    std::string known;
    for (const Material& m : materials)
      known += fmt::format("{}'{}'", known.empty() ? "" : ", ", m.name);
    region.fail("material", fmt::format("no [[material]] of this name (defined: {})", known));
  }
  return *index;
}

RegionState read_state(TableReader& region, const MaterialTable& materials, int material) {
  RegionState state;
  state.material = material;
  state.density = region.require_number("density", Range::greater_than(0));
  state.internal_energy = read_internal_energy(region, materials[material], state.density);
  if (auto radial = region.get_table("velocity_radial")) {
    if (region.has("velocity"))
      region.fail("velocity", "give either velocity or velocity_radial, not both");
    const double u0 = radial->require_number("u0", Range::finite());
    const double r0 = radial->require_number("r0", Range::greater_than(0));
    const Vec2 centre = radial->require_vec2("centre");
    radial->reject_unknown_keys();
    state.radial_velocity = RadialVelocity{u0, r0, centre[0], centre[1]};
  }
  state.velocity = region.get_vec2("velocity", {0.0, 0.0});
  state.is_void = region.get_bool("void", false);
  if (state.is_void && materials[material].has_strength())
    region.fail("void", fmt::format("void particles carry no strength, but material '{}' has a "
                                    "[material.strength] table: give the void its own material",
                                    materials[material].name));
  return state;
}

// The particle's initial velocity: uniform, or eq. (55) about the region's centre.
Vec2 velocity_at(const TableReader& region, const RegionState& state, const Point& p) {
  if (!state.radial_velocity) return state.velocity;
  const RadialVelocity& radial = *state.radial_velocity;
  const double dx = p.x - radial.centre_x, dy = p.y - radial.centre_y;
  const double r = std::hypot(dx, dy);
  if (!(r > 1e-9 * radial.r0))
    region.fail("velocity_radial",
                fmt::format("a particle of this region lies at the centre ({}, {}), where "
                            "u_r = u0 r0 / r is undefined",
                            radial.centre_x, radial.centre_y));
  const double u_r = radial.u0 * radial.r0 / r;
  return {u_r * dx / r, u_r * dy / r};
}

[[noreturn]] void fail_empty_region(const TableReader& region, const RegionFill& fill,
                                    const Domain& domain) {
  if (fill.covered_by_later > 0)
    region.fail_table(
        fmt::format("generates no particles: all {} of its lattice points lie "
                    "inside later regions, which override it",
                    fill.covered_by_later));
  region.fail_table(
      fmt::format("generates no particles: no lattice point lies inside both its "
                  "shape and the domain x in ({}, {}), y in ({}, {}); check its "
                  "position, and that its spacing is smaller than the shape",
                  domain.x_min, domain.x_max, domain.y_min, domain.y_max));
}

}  // namespace

std::vector<double> add_region_particles(TableReader& deck, const MaterialTable& materials,
                                         const Domain& domain, Particles& particles) {
  std::vector<TableReader> tables = deck.require_array_of_tables("region");
  std::vector<RegionGeometry> geometries;
  std::vector<RegionState> states;
  for (TableReader& region : tables) {
    const int material = read_material_index(region, materials);
    geometries.push_back(read_geometry(region, domain));
    states.push_back(read_state(region, materials, material));
    region.reject_unknown_keys();
  }

  const std::vector<RegionFill> fills = fill_regions(geometries, domain);
  std::vector<double> specified_mass(materials.size(), 0.0);
  for (std::size_t k = 0; k < fills.size(); ++k) {
    if (fills[k].points.empty()) fail_empty_region(tables[k], fills[k], domain);
    const RegionState& s = states[k];
    if (!s.is_void)
      specified_mass[static_cast<std::size_t>(s.material)] +=
          s.density * owned_area(geometries, k, domain);
    for (std::size_t n = 0; n < fills[k].points.size(); ++n) {
      const Point& p = fills[k].points[n];
      const Vec2 velocity = velocity_at(tables[k], s, p);
      particles.add(p.x, p.y, velocity[0], velocity[1], s.density * fills[k].cell_area[n],
                    s.density, s.internal_energy, s.material, s.is_void);
    }
  }
  return specified_mass;
}

}  // namespace tessera
