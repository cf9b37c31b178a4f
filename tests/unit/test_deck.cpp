// Deck reader: a good deck gives the expected Problem; every kind of broken deck gives one
// clear InputError naming the key and the line; overrides.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/setup/material_library.hpp"
#include "tessera/setup/regions.hpp"

namespace tessera {
namespace {

// Line numbers matter: the broken-deck cases below refer to them.
constexpr const char* kGoodDeck = R"([run]
end_time = 0.2
cfl = 0.4
reconstruction = "muscl"

[domain]
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 0.5

[[material]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4

[[region]]
material = "gas"
shape = "rectangle"
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 0.5
spacing = 0.1
density = 1.0
pressure = 1.0
velocity = [2.0, 0.0]

[[region]]
material = "gas"
shape = "circle"
centre = [0.5, 0.25]
radius = 0.1
spacing = 0.05
density = 2.0
internal_energy = 3.0
)";

// Beryllium with the paper's Osborne parameters (section 4.2.1, g-cm-us units, Mbar).
constexpr const char* kBerylliumDeck = R"([run]
end_time = 1e-6

[domain]
x_min = 0.0
x_max = 0.01
y_min = 0.0
y_max = 0.01

[[material]]
name = "beryllium"
eos = "osborne"
a1 = 0.951168
a2 = 0.345301
a2_star = -0.345301
b0 = 0.926914
b1 = 2.948420
b2 = 0.507979
c0 = 0.564362
c1 = 0.620422
e0 = 0.800000
rho0 = 1.845
p_min = -0.10
hugoniot_slope = 1.124

[[region]]
material = "beryllium"
shape = "rectangle"
x_min = 0.0
x_max = 0.01
y_min = 0.0
y_max = 0.01
spacing = 0.001
density = 1845.0
pressure = 1e9
)";

// The deck with the first occurrence of `from` replaced by `to`.
std::string deck_with(std::string deck, const std::string& from, const std::string& to) {
  const auto at = deck.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return deck.replace(at, from.size(), to);
}

std::string good_deck_with(const std::string& from, const std::string& to) {
  return deck_with(kGoodDeck, from, to);
}

std::string beryllium_deck_with(const std::string& from, const std::string& to) {
  return deck_with(kBerylliumDeck, from, to);
}

std::filesystem::path write_deck(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / (name + ".toml");
  std::ofstream(path) << text;
  return path;
}

std::filesystem::path example(const char* name) {
  return std::filesystem::path(TESSERA_SOURCE_DIR) / "examples" / name;
}

std::size_t count_material_density(const Problem& problem, double density) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < problem.particles.size(); ++i)
    n += problem.particles.density[i] == density ? 1 : 0;
  return n;
}

// Every entry of data/materials.toml is a material a deck can use as it stands, names where
// its numbers come from, and has a strength model when it has a strength table.
TEST(Deck, EveryLibraryEntryLoadsAndNamesItsSource) {
  const MaterialLibrary library = load_material_library(material_library_path());
  ASSERT_GE(library.names().size(), 18u);
  for (const std::string& name : library.names()) {
    SCOPED_TRACE(name);
    const toml::table& entry = *library.entry(name);
    EXPECT_GT(entry["source"].value_or(std::string()).size(), 10u);
    const double density = entry["reference_density"].value_or(entry["rho0"].value_or(0.0) * 1000.0);
    ASSERT_GT(density, 0.0);
    const std::string deck = fmt::format(R"([run]
end_time = 1e-6

[domain]
x_min = 0.0
x_max = 0.01
y_min = 0.0
y_max = 0.01

[[material]]
name = "m"
library = "{}"

[[region]]
material = "m"
shape = "rectangle"
x_min = 0.0
x_max = 0.01
y_min = 0.0
y_max = 0.01
spacing = 0.001
density = {}
internal_energy = 0.0
)", name, density);
    const Problem problem = load_deck(write_deck("library_" + name, deck));
    ASSERT_EQ(problem.materials.size(), 1u);
    EXPECT_EQ(problem.materials[0].has_strength(), entry.contains("strength"));
    EXPECT_TRUE(std::isfinite(problem.particles.pressure[0]));
  }
}

TEST(Deck, GoodDeckGivesTheExpectedProblem) {
  const Problem problem = load_deck(write_deck("good", kGoodDeck));
  EXPECT_EQ(problem.name, "good");
  EXPECT_DOUBLE_EQ(problem.run.end_time, 0.2);
  EXPECT_DOUBLE_EQ(problem.run.cfl, 0.4);
  EXPECT_EQ(problem.run.reconstruction, Reconstruction::muscl);
  EXPECT_EQ(problem.run.riemann_solver, "dukowicz");
  EXPECT_EQ(problem.run.mesh_rebuild_every, 1);
  EXPECT_DOUBLE_EQ(problem.output.snapshot_interval, 0.0);
  EXPECT_DOUBLE_EQ(problem.domain.y_max, 0.5);
  ASSERT_EQ(problem.materials.size(), 1u);
  EXPECT_EQ(problem.materials[0].name, "gas");
  EXPECT_DOUBLE_EQ(problem.materials[0].hugoniot_slope, 1.2);  // (gamma + 1) / 2

  // Region 0: a 10 x 5 square lattice, less the 2 points inside the circle of region 1.
  // Region 1: 12 of the 4 x 4 points of its own lattice lie inside the circle.
  const Particles& p = problem.particles;
  ASSERT_EQ(p.size(), 60u);
  EXPECT_EQ(count_material_density(problem, 1.0), 48u);
  EXPECT_EQ(count_material_density(problem, 2.0), 12u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool ambient = p.density[i] == 1.0;
    EXPECT_DOUBLE_EQ(p.mass[i], ambient ? 1.0 * 0.1 * 0.1 : 2.0 * 0.05 * 0.05);
    EXPECT_DOUBLE_EQ(p.internal_energy[i], ambient ? 1.0 / (0.4 * 1.0) : 3.0);
    EXPECT_DOUBLE_EQ(p.pressure[i], ambient ? 1.0 : 0.4 * 2.0 * 3.0);
    EXPECT_DOUBLE_EQ(p.sound_speed[i], std::sqrt(1.4 * p.pressure[i] / p.density[i]));
    EXPECT_DOUBLE_EQ(p.u[i], ambient ? 2.0 : 0.0);
    EXPECT_DOUBLE_EQ(p.v[i], 0.0);
    EXPECT_EQ(p.material[i], 0);
    EXPECT_EQ(p.is_void[i], 0);
  }
}

TEST(Deck, BerylliumOsborneMaterialLoads) {
  const Problem problem = load_deck(write_deck("beryllium", kBerylliumDeck));
  ASSERT_EQ(problem.materials.size(), 1u);
  const Material& beryllium = problem.materials[0];
  EXPECT_EQ(beryllium.eos->name(), "osborne");
  EXPECT_DOUBLE_EQ(beryllium.hugoniot_slope, 1.124);
  EXPECT_DOUBLE_EQ(beryllium.eos->min_pressure(), -0.10e11);  // -0.10 Mbar
  // The paper's units are converted: c0 = sqrt(a1 / (rho0 e0)) cm/us at the reference state.
  EXPECT_NEAR(std::sqrt(beryllium.eos->sound_speed_squared(1845.0, 0.0)),
              1e4 * std::sqrt(0.951168 / (1.845 * 0.8)), 1e-9);

  const Particles& p = problem.particles;
  ASSERT_EQ(p.size(), 100u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GT(p.internal_energy[i], 0.0);  // 10 kbar at rho0 is all thermal pressure
    EXPECT_NEAR(p.pressure[i], 1e9, 1e-6);
  }
}

constexpr const char* kBerylliumStrength = R"(hugoniot_slope = 1.124

[material.strength]
model = "elastic_perfectly_plastic"
shear_modulus = 1.51e11
yield_stress = 3.3e8
)";

TEST(Deck, StrengthTableGivesAnElasticPerfectlyPlasticSolid) {
  const Problem paper = load_deck(write_deck(
      "beryllium_strength", beryllium_deck_with("hugoniot_slope = 1.124\n", kBerylliumStrength)));
  const Material& beryllium = paper.materials[0];
  ASSERT_TRUE(beryllium.has_strength());
  EXPECT_EQ(beryllium.strength->name(), "elastic_perfectly_plastic");
  const StrengthState any{1845.0, 0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(beryllium.strength->shear_modulus(any), 1.51e11);
  EXPECT_DOUBLE_EQ(beryllium.strength->yield_stress(any), 3.3e8);
  EXPECT_EQ(beryllium.yield_criterion, YieldCriterion::paper);  // the default
  const Problem von_mises = load_deck(
      write_deck("beryllium_von_mises",
                 beryllium_deck_with("hugoniot_slope = 1.124\n",
                                     std::string(kBerylliumStrength) +
                                         "yield_criterion = \"plane_strain_von_mises\"\n")));
  EXPECT_EQ(von_mises.materials[0].yield_criterion, YieldCriterion::plane_strain_von_mises);
  EXPECT_FALSE(load_deck(write_deck("beryllium_fluid", kBerylliumDeck)).materials[0].has_strength());
}

TEST(Deck, LaterRegionOverridesEarlierOne) {
  const Problem problem = load_deck(write_deck("overlap", kGoodDeck));
  const Particles& p = problem.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool in_circle = std::hypot(p.x[i] - 0.5, p.y[i] - 0.25) <= 0.1;
    EXPECT_EQ(p.density[i] == 2.0, in_circle) << p.x[i] << ", " << p.y[i];
  }
}

TEST(Deck, OverridesAreSetBeforeValidation) {
  const Problem problem =
      load_deck(write_deck("overridden", kGoodDeck),
                {"run.cfl=0.3", "region[1].density = 4.0", "output.snapshot_interval=0.01",
                 "run.reconstruction=first_order", "region[0].velocity=[0.0, -1.0]"});
  EXPECT_DOUBLE_EQ(problem.run.cfl, 0.3);
  EXPECT_EQ(problem.run.reconstruction, Reconstruction::first_order);
  EXPECT_DOUBLE_EQ(problem.output.snapshot_interval, 0.01);
  EXPECT_EQ(count_material_density(problem, 4.0), 12u);
  EXPECT_EQ(count_material_density(problem, 2.0), 0u);
  EXPECT_DOUBLE_EQ(problem.particles.v[0], -1.0);
}

TEST(Deck, HexagonalLatticeWithJitterIsReproducible) {
  const std::string deck = good_deck_with("spacing = 0.1", R"(spacing = 0.1
lattice = "hexagonal"
jitter = 0.3)");
  const Problem first = load_deck(write_deck("hexagonal", deck));
  const Problem second = load_deck(write_deck("hexagonal", deck));
  ASSERT_EQ(first.particles.size(), second.particles.size());
  EXPECT_EQ(first.particles.x, second.particles.x);
  EXPECT_EQ(first.particles.y, second.particles.y);
  const double hexagonal_cell = 0.5 * std::sqrt(3.0) * 0.1 * 0.1;
  EXPECT_DOUBLE_EQ(first.particles.mass[0], hexagonal_cell);
}

TEST(Regions, HexagonalRowsAreShiftedAndSpaced) {
  const double h = 0.1, row = 0.5 * std::sqrt(3.0) * h;
  const BoundingBox box{0.0, 1.0, 0.0, 0.5};
  const auto points = lattice_points(Lattice::hexagonal, h, box, box);
  // 6 rows (y = row/2 ... 5.5 row <= 0.5 - row/4); even rows 10 points, odd rows 9.
  ASSERT_EQ(points.size(), 3u * 10u + 3u * 9u);
  EXPECT_DOUBLE_EQ(points[0].x, 0.05);
  EXPECT_DOUBLE_EQ(points[0].y, 0.5 * row);
  EXPECT_DOUBLE_EQ(points[10].x, 0.1);
  EXPECT_DOUBLE_EQ(points[10].y, 1.5 * row);
}

TEST(Regions, WindowKeepsTheSameLatticePoints) {
  const double h = 0.1;
  const BoundingBox box{-10.0, 10.0, -10.0, 10.0}, window{0.0, 1.0, 0.0, 1.0};
  const auto points = lattice_points(Lattice::hexagonal, h, box, window);
  const auto all = lattice_points(Lattice::hexagonal, h, box, box);
  std::vector<Point> in_window;
  for (const Point& p : all)
    if (p.x >= 0.0 && p.x <= 1.0 && p.y >= 0.0 && p.y <= 1.0) in_window.push_back(p);
  ASSERT_EQ(points.size(), in_window.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_EQ(points[k].x, in_window[k].x);
    EXPECT_EQ(points[k].y, in_window[k].y);
  }
}

TEST(Regions, JitterStaysWithinItsFractionOfTheSpacing) {
  const Domain domain{0.0, 1.0, 0.0, 1.0};
  const auto unit_square = [](double jitter) {
    RegionGeometry region;
    region.shape = Rectangle{0, 1, 0, 1};
    region.spacing = 0.1;
    region.jitter = jitter;
    return std::vector<RegionGeometry>{region};
  };
  const std::vector<RegionGeometry> plain = unit_square(0.0), jittered = unit_square(0.4);
  const auto a = fill_regions(plain, domain)[0].points;
  const auto b = fill_regions(jittered, domain)[0].points;
  ASSERT_EQ(a.size(), 100u);
  ASSERT_EQ(b.size(), 100u);
  double largest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    largest = std::max({largest, std::abs(a[i].x - b[i].x), std::abs(a[i].y - b[i].y)});
  EXPECT_LE(largest, 0.04);
  EXPECT_GT(largest, 0.02);
}

TEST(Examples, SodIsA200By10SquareLattice) {
  const Problem sod = load_deck(example("sod.toml"));
  EXPECT_EQ(sod.name, "sod");
  ASSERT_EQ(sod.particles.size(), 2000u);
  EXPECT_EQ(count_material_density(sod, 1.0), 1000u);
  EXPECT_EQ(count_material_density(sod, 0.125), 1000u);
  EXPECT_DOUBLE_EQ(sod.particles.mass[0], 1.0 * 0.005 * 0.005);
  EXPECT_DOUBLE_EQ(sod.run.end_time, 0.2);
}

TEST(Examples, SedovChargeHoldsItsEnergy) {
  const Problem sedov = load_deck(example("sedov.toml"));
  ASSERT_EQ(sedov.particles.size(), 10000u);
  double charge_energy = 0.0, charge_area = 0.0;
  const Particles& p = sedov.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.pressure[i] > 1.0) {
      charge_energy += p.mass[i] * p.internal_energy[i];
      charge_area += p.volume(i);
    }
  // E0 = 1 over the circle's area pi r^2; the lattice cells inside it carry their share.
  EXPECT_NEAR(charge_energy, charge_area / (M_PI * 0.04 * 0.04), 1e-12);
  EXPECT_NEAR(charge_energy, 1.0, 0.05);
}

TEST(Examples, BlastLatticesMeetWithoutGapsOrCrowding) {
  const Problem demo = load_deck(example("blast.toml"));
  const Particles& p = demo.particles;
  EXPECT_GT(p.size(), 9000u);
  EXPECT_LT(p.size(), 13000u);
  double closest = 1.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      closest = std::min(closest, std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]));
  EXPECT_NEAR(closest, 0.01, 1e-9);
}

struct BrokenDeck {
  std::string name;
  std::string text;  // empty: no file is written
  std::vector<std::string> overrides;
  std::vector<std::string> expected;  // fragments of the message
};

std::ostream& operator<<(std::ostream& os, const BrokenDeck& deck) { return os << deck.name; }

std::vector<BrokenDeck> broken_decks() {
  const std::string good = kGoodDeck;
  return {
      {"unknown_key",
       good_deck_with("cfl = 0.4", "cfll = 0.4"),
       {},
       {"unknown_key.toml:3:", "unknown key 'run.cfll'", "allowed: end_time, cfl,"}},
      {"unknown_table",
       good + "[solver]\nkind = 1\n",
       {},
       {":37:", "unknown key 'solver'", "allowed: run, domain, material, region,"}},
      {"void_motion_unknown",
       good + "[void]\nmotion = \"hydro\"\n",
       {},
       {":38:", "void.motion", "kinematic", "paper"}},
      {"void_remove_fraction_out_of_range",
       good + "[void]\nremove_fraction = 0.9\n",
       {},
       {":38:", "void.remove_fraction = 0.9", "must be in [0, 0.5]"}},
      {"void_flow_time_with_kinematic_void",
       good + "[void]\nflow_time = 1e-6\n",
       {},
       {":38:", "void.flow_time", "motion = \"paper\" only", "remove the key"}},
      {"void_paper_needs_flow_time",
       good + "[void]\nmotion = \"paper\"\n",
       {},
       {":37:", "void.flow_time"}},
      {"void_split_ratio_too_small",
       good + "[void]\nsplit_ratio = 1.5\n",
       {},
       {":38:", "void.split_ratio = 1.5", ">= 2"}},
      {"wrong_type",
       good_deck_with("end_time = 0.2", "end_time = \"soon\""),
       {},
       {":2:", "run.end_time = 'soon'", "must be a number > 0"}},
      {"cfl_out_of_range",
       good_deck_with("cfl = 0.4", "cfl = 1.5"),
       {},
       {":3:", "run.cfl = 1.5", "must be in (0, 1]"}},
      {"missing_end_time",
       good_deck_with("end_time = 0.2\n", ""),
       {},
       {":1:", "run.end_time: missing required key"}},
      {"integer_expected",
       good_deck_with("cfl = 0.4", "mesh_rebuild_every = 2.5"),
       {},
       {":3:", "run.mesh_rebuild_every = 2.5", "must be an integer in [1, 2147483647]"}},
      {"unknown_reconstruction",
       good_deck_with("\"muscl\"", "\"mucsl\""),
       {},
       {":4:", "run.reconstruction = 'mucsl'", "(allowed: 'muscl', 'first_order')"}},
      {"empty_domain",
       good_deck_with("x_max = 1.0", "x_max = 0.0"),
       {},
       {":8:", "domain.x_max = 0.0", "must be greater than domain.x_min = 0"}},
      {"unknown_eos",
       good_deck_with("\"ideal_gas\"", "\"van_der_waals\""),
       {},
       {":14:", "material[0].eos = 'van_der_waals'", "'ideal_gas', 'stiffened_gas'"}},
      {"gamma_too_small",
       good_deck_with("gamma = 1.4", "gamma = 1.0"),
       {},
       {":15:", "material[0].gamma = 1.0", "must be > 1"}},
      {"duplicate_material",
       good_deck_with("[[region]]",
                      "[[material]]\nname = \"gas\"\n"
                      "eos = \"ideal_gas\"\ngamma = 1.67\n\n"
                      "[[region]]"),
       {},
       {":18:", "material[1].name = 'gas'", "already defined"}},
      {"stiffened_gas_needs_slope",
       good_deck_with("eos = \"ideal_gas\"\ngamma = 1.4",
                      "eos = \"stiffened_gas\"\nreference_density = 1.0\n"
                      "bulk_sound_speed = 1.0\ngruneisen_gamma = 2.0"),
       {},
       {":12:", "material[0].hugoniot_slope: missing required key"}},
      {"osborne_missing_key",
       beryllium_deck_with("b1 = 2.948420\n", ""),
       {},
       {"osborne_missing_key.toml:10:", "material[0].b1: missing required key"}},
      {"strength_missing_yield",
       deck_with(beryllium_deck_with("hugoniot_slope = 1.124\n", kBerylliumStrength),
                 "yield_stress = 3.3e8\n", ""),
       {},
       {":26:", "material[0].strength.yield_stress: missing required key"}},
      {"strength_unknown_criterion",
       deck_with(beryllium_deck_with("hugoniot_slope = 1.124\n", kBerylliumStrength),
                 "yield_stress = 3.3e8\n", "yield_stress = 3.3e8\nyield_criterion = \"tresca\"\n"),
       {},
       {":30:", "yield_criterion = 'tresca'", "'paper', 'plane_strain_von_mises'"}},
      {"osborne_needs_slope",
       beryllium_deck_with("hugoniot_slope = 1.124\n", ""),
       {},
       {":10:", "material[0].hugoniot_slope: missing required key"}},
      {"osborne_positive_tension_limit",
       beryllium_deck_with("p_min = -0.10", "p_min = 0.10"),
       {},
       {":23:", "material[0].p_min = 0.1", "must be in [-inf, 0]"}},
      {"unknown_material",
       good_deck_with("material = \"gas\"", "material = \"air\""),
       {},
       {":18:", "region[0].material = 'air'", "defined: 'gas'"}},
      {"negative_spacing",
       good_deck_with("spacing = 0.1", "spacing = -0.1"),
       {},
       {":24:", "region[0].spacing = -0.1", "must be > 0"}},
      {"jitter_too_large",
       good_deck_with("spacing = 0.1", "spacing = 0.1\njitter = 0.5"),
       {},
       {":25:", "region[0].jitter = 0.5", "in [0, 0.4]"}},
      {"pressure_and_internal_energy",
       good_deck_with("pressure = 1.0", "pressure = 1.0\ninternal_energy = 2.0"),
       {},
       {":27:", "region[0].internal_energy = 2.0", "not both"}},
      {"neither_pressure_nor_internal_energy",
       good_deck_with("pressure = 1.0\n", ""),
       {},
       {":17:", "region[0]: missing pressure [Pa] or internal_energy [J/kg]"}},
      {"negative_internal_energy",
       good_deck_with("internal_energy = 3.0", "internal_energy = -3.0"),
       {},
       {":36:", "region[1].internal_energy = -3.0", ">= 0"}},
      {"bad_velocity",
       good_deck_with("[2.0, 0.0]", "[2.0]"),
       {},
       {":27:", "region[0].velocity = [ 2.0 ]", "pair of numbers"}},
      {"circle_with_rectangle_keys",
       good_deck_with("radius = 0.1", "radius = 0.1\nx_min = 0.0"),
       {},
       {":34:", "unknown key 'region[1].x_min' (allowed: material, shape, centre, radius,"}},
      {"region_outside_domain",
       good_deck_with("[0.5, 0.25]", "[5.0, 5.0]"),
       {},
       {":29:", "region[1]: generates no particles", "domain x in (0, 1), y in (0, 0.5)"}},
      {"region_covered_by_later_one",
       good + "\n[[region]]\nmaterial = \"gas\"\nshape = \"rectangle\"\nx_min = 0.3\n"
              "x_max = 0.7\ny_min = 0.1\ny_max = 0.4\nspacing = 0.1\ndensity = 1.0\n"
              "pressure = 1.0\n",
       {},
       {":29:", "region[1]: generates no particles", "all 12 of its lattice points"}},
      {"no_regions",
       good.substr(0, good.find("[[region]]")),
       {},
       {":1:1: region: missing required key"}},
      {"syntax_error",
       good_deck_with("cfl = 0.4", "cfl = = 0.4"),
       {},
       {"syntax_error.toml:3:", "TOML syntax error"}},
      {"missing_file", "", {}, {"missing_file.toml: cannot open the deck file"}},
      {"override_without_equals",
       good,
       {"run.cfl"},
       {"override 'run.cfl': malformed override: expected key=value"}},
      {"override_of_unknown_key",
       good,
       {"run.cfll=0.3"},
       {"override 'run.cfll=0.3': unknown key 'run.cfll'"}},
      {"override_out_of_range",
       good,
       {"run.cfl=2"},
       {"override 'run.cfl=2': run.cfl = 2: must be in (0, 1]"}},
      {"override_of_missing_region",
       good,
       {"region[2].density=1.0"},
       {"override 'region[2].density=1.0': the deck has no region[2] (it has 2"}},
      {"negative_density",
       good_deck_with("density = 1.0", "density = -1.0"),
       {},
       {":25:", "region[0].density = -1.0", "must be > 0"}},
      {"negative_density_by_override",
       good,
       {"region[0].density=-1"},
       {"override 'region[0].density=-1'", "region[0].density = -1", "must be > 0"}},
      {"cfl_zero",
       good_deck_with("cfl = 0.4", "cfl = 0"),
       {},
       {":3:", "run.cfl = 0", "must be in (0, 1]"}},
      {"end_time_infinite",
       good,
       {"run.end_time=inf"},
       {"run.end_time = inf", "must be a finite number > 0"}},
      {"velocity_nan_on_one_line",
       good,
       {"region[0].velocity=[nan,0.0]"},
       {"region[0].velocity = [ nan, 0.0 ]", "must be a pair of finite numbers"}},
      {"riemann_solver_unknown",
       good,
       {"run.riemann_solver=\"hllc\""},
       {"run.riemann_solver", "hllc", "dukowicz"}},
      {"pressure_beyond_a_double",
       good,
       {"region[0].pressure=1e308"},
       {"region[0].pressure = 1e+308", "beyond what a double holds"}},
      {"mesh_face_margin_out_of_range",
       good,
       {"mesh.face_margin=0.5"},
       {"mesh.face_margin = 0.5", "must be in [0.01, 0.4]"}},
      {"dt_max_growth_below_one",
       good_deck_with("cfl = 0.4", "dt_max_growth = 0.5"),
       {},
       {":3:", "run.dt_max_growth = 0.5", "must be in [1, 10]"}},
      {"max_steps_zero",
       good_deck_with("cfl = 0.4", "max_steps = 0"),
       {},
       {":3:", "run.max_steps = 0", "must be >= 1"}},
      {"thermal_softening_without_a_temperature",
       good_deck_with("gamma = 1.4", "gamma = 1.4\n[material.strength]\nmodel = \"johnson_cook\"\n"
                                     "shear_modulus = 1e9\nyield_stress = 1e6\n"
                                     "thermal_softening_exponent = 1.0\nmelt_temperature = 900.0"),
       {},
       {":20:", "material[0].strength.thermal_softening_exponent", "give the material specific_heat"}},
      {"room_temperature_without_specific_heat",
       good_deck_with("gamma = 1.4", "gamma = 1.4\nroom_temperature = 300.0"),
       {},
       {":16:", "material[0].room_temperature = 300.0", "needs specific_heat too"}},
      {"room_temperature_of_an_ideal_gas",
       good_deck_with("gamma = 1.4", "gamma = 1.4\nspecific_heat = 718.0\nroom_temperature = 300.0"),
       {},
       {":17:", "material[0].room_temperature = 300.0", "does not apply to an ideal gas"}},
      {"failure_without_a_criterion",
       good_deck_with("gamma = 1.4", "gamma = 1.4\n[material.failure]\n"),
       {},
       {":16:", "material[0].failure", "gives no criterion"}},
      {"negative_spall_strength",
       good_deck_with("gamma = 1.4", "gamma = 1.4\n[material.failure]\nspall_strength = -1e9"),
       {},
       {":17:", "material[0].failure.spall_strength = -1000000000.0", "must be > 0"}},
      {"unknown_failure_key",
       good_deck_with("gamma = 1.4", "gamma = 1.4\n[material.failure]\nspall_strength = 1e9\nspall = 2"),
       {},
       {":18:", "material[0].failure.spall", "unknown key"}},
      {"old_walls_key",
       good_deck_with("y_max = 0.5\n", "y_max = 0.5\nwalls = \"periodic\"\n"),
       {},
       {":11:", "domain.walls = 'periodic'", "is replaced by the table [domain.boundaries]"}},
      {"unknown_boundary_kind",
       good_deck_with("y_max = 0.5\n", "y_max = 0.5\n[domain.boundaries]\nx_max = \"open\"\n"),
       {},
       {":12:", "domain.boundaries.x_max = 'open'", "'wall', 'outflow', 'periodic'"}},
      {"unknown_boundary_side",
       good_deck_with("y_max = 0.5\n", "y_max = 0.5\n[domain.boundaries]\nleft = \"wall\"\n"),
       {},
       {":12:", "domain.boundaries.left", "unknown key"}},
      {"periodic_on_one_side",
       good_deck_with("y_max = 0.5\n",
                      "y_max = 0.5\n[domain.boundaries]\ny_min = \"wall\"\ny_max = \"periodic\"\n"),
       {},
       {":13:", "domain.boundaries.y_max", "make y_min \"periodic\" too"}},
      {"inflow_through_an_outflow",
       good_deck_with("y_max = 0.5\n",
                      "y_max = 0.5\n[domain.boundaries]\nx_min = \"outflow\"\n") +
           "\n[[inflow]]\nwall = \"x_min\"\nfrom = 0.0\nto = 0.5\nspeed = 1.0\nspacing = 0.1\n"
           "material = \"gas\"\ndensity = 1.0\n",
       {},
       {"inflow[0].wall = 'x_min'", "makes x_min an outflow"}},
      {"table_expected",
       "output = 1\n" + good,
       {},
       {":1:", "output = 1", "must be a table [output]"}},
      {"duplicate_key_is_a_syntax_error",
       good_deck_with("cfl = 0.4", "cfl = 0.4\ncfl = 0.5"),
       {},
       {":4:", "TOML syntax error"}},
      {"unterminated_string",
       good_deck_with("name = \"gas\"", "name = \"gas"),
       {},
       {":13:", "TOML syntax error"}},
      {"velocity_of_wrong_type",
       good_deck_with("[2.0, 0.0]", "\"fast\""),
       {},
       {":27:", "region[0].velocity = 'fast'", "pair of numbers"}},
      {"unknown_shape",
       good_deck_with("\"circle\"", "\"ellipse\""),
       {},
       {":31:", "region[1].shape = 'ellipse'", "'rectangle', 'circle', 'annulus', 'polygon'"}},
      {"region_smaller_than_its_spacing",
       good_deck_with("radius = 0.1", "radius = 0.01"),
       {},
       {":29:", "region[1]: generates no particles", "spacing is smaller than the shape"}},
      {"rectangle_outside_domain",
       good_deck_with("x_min = 0.0\nx_max = 1.0\ny_min = 0.0\ny_max = 0.5\nspacing",
                      "x_min = 2.0\nx_max = 3.0\ny_min = 0.0\ny_max = 0.5\nspacing"),
       {},
       {":17:", "region[0]: generates no particles", "domain x in (0, 1)"}},
      {"unknown_library_entry",
       good_deck_with("eos = \"ideal_gas\"\ngamma = 1.4", "library = \"unobtainium\""),
       {},
       {":14:", "material[0].library = 'unobtainium'", "no such entry in the materials library",
        "'aluminium', 'steel', 'beryllium'"}},
      {"library_of_wrong_type",
       good_deck_with("eos = \"ideal_gas\"\ngamma = 1.4", "library = 3"),
       {},
       {":14:", "material[0].library = 3", "must be a string"}},
      {"library_eos_changed",
       good_deck_with("eos = \"ideal_gas\"", "library = \"aluminium\"\neos = \"ideal_gas\""),
       {},
       {":15:", "material[0].eos = 'ideal_gas'", "differs from library entry 'aluminium'"}},
      {"library_override_out_of_range",
       good_deck_with("eos = \"ideal_gas\"\ngamma = 1.4",
                      "library = \"aluminium\"\nbulk_sound_speed = -1.0"),
       {},
       {":15:", "material[0].bulk_sound_speed = -1.0", "must be > 0"}},
      {"library_strength_override_out_of_range",
       good_deck_with("eos = \"ideal_gas\"\ngamma = 1.4",
                      "library = \"aluminium\"\n[material.strength]\nyield_stress = 0.0"),
       {},
       {":16:", "material[0].strength.yield_stress = 0.0", "must be > 0"}},
      {"library_unknown_key",
       good_deck_with("eos = \"ideal_gas\"\ngamma = 1.4", "library = \"steel\"\ngamma = 1.4"),
       {},
       {":15:", "unknown key 'material[0].gamma'"}},
      {"annulus_inner_radius_too_large",
       good_deck_with("shape = \"circle\"\ncentre = [0.5, 0.25]\nradius = 0.1",
                      "shape = \"annulus\"\ncentre = [0.5, 0.25]\ninner_radius = 0.2\n"
                      "outer_radius = 0.1"),
       {},
       {":34:", "region[1].outer_radius = 0.1", "must be greater than region[1].inner_radius"}},
      {"polygon_self_intersecting",
       good_deck_with("shape = \"circle\"\ncentre = [0.5, 0.25]\nradius = 0.1",
                      "shape = \"polygon\"\nvertices = [[0.1, 0.1], [0.4, 0.4], [0.4, 0.1], "
                      "[0.1, 0.4]]"),
       {},
       {":32:", "region[1].vertices = ", "must be a simple polygon"}},
      {"polygon_with_two_vertices",
       good_deck_with("shape = \"circle\"\ncentre = [0.5, 0.25]\nradius = 0.1",
                      "shape = \"polygon\"\nvertices = [[0.1, 0.1], [0.4, 0.4]]"),
       {},
       {":32:", "region[1].vertices", "must be a list of at least 3 pairs"}},
      {"polygon_vertex_not_a_pair",
       good_deck_with("shape = \"circle\"\ncentre = [0.5, 0.25]\nradius = 0.1",
                      "shape = \"polygon\"\nvertices = [[0.1, 0.1], [0.4, 0.4], [0.4]]"),
       {},
       {":32:", "region[1].vertices", "element 2 must be a pair of finite numbers"}},
      {"rings_on_a_rectangle",
       good_deck_with("spacing = 0.1", "lattice = \"rings\""),
       {},
       {":24:", "region[0].lattice = 'rings'", "needs shape = 'annulus'"}},
      {"rings_without_n_per_ring",
       good_deck_with("shape = \"circle\"\ncentre = [0.5, 0.25]\nradius = 0.1\nspacing = 0.05",
                      "shape = \"annulus\"\ncentre = [0.5, 0.25]\ninner_radius = 0.05\n"
                      "outer_radius = 0.1\nlattice = \"rings\"\nn_rings = 2"),
       {},
       {":29:", "region[1].n_per_ring: missing required key", "needs n_per_ring"}},
      {"rings_with_a_spacing",
       good_deck_with("shape = \"circle\"\ncentre = [0.5, 0.25]\nradius = 0.1",
                      "shape = \"annulus\"\ncentre = [0.5, 0.25]\ninner_radius = 0.05\n"
                      "outer_radius = 0.1\nlattice = \"rings\"\nn_rings = 2\nn_per_ring = 16"),
       {},
       {":38:", "unknown key 'region[1].spacing'"}},
      {"n_rings_not_an_integer",
       good_deck_with("shape = \"circle\"\ncentre = [0.5, 0.25]\nradius = 0.1\nspacing = 0.05",
                      "shape = \"annulus\"\ncentre = [0.5, 0.25]\ninner_radius = 0.05\n"
                      "outer_radius = 0.1\nlattice = \"rings\"\nn_rings = 2.5\nn_per_ring = 16"),
       {},
       {":36:", "region[1].n_rings = 2.5", "must be an integer"}},
      {"ring_rotation_of_a_whole_step",
       good_deck_with("shape = \"circle\"\ncentre = [0.5, 0.25]\nradius = 0.1\nspacing = 0.05",
                      "shape = \"annulus\"\ncentre = [0.5, 0.25]\ninner_radius = 0.05\n"
                      "outer_radius = 0.1\nlattice = \"rings\"\nn_rings = 2\nn_per_ring = 16\n"
                      "ring_rotation = 1.0"),
       {},
       {":38:", "region[1].ring_rotation = 1.0", "must be in [0, 1)"}},
      {"spacing_growth_on_hexagonal_lattice",
       good_deck_with("spacing = 0.1", "spacing = 0.1\nlattice = \"hexagonal\"\nspacing_growth = 1.1"),
       {},
       {":26:", "region[0].spacing_growth = 1.1", "needs lattice = 'square'"}},
      {"spacing_growth_without_grow_from",
       good_deck_with("spacing = 0.1", "spacing = 0.1\nspacing_growth = 1.1"),
       {},
       {":17:", "region[0].grow_from: missing required key", "'x_min', 'x_max'"}},
      {"spacing_growth_too_large",
       good_deck_with("spacing = 0.1", "spacing = 0.1\nspacing_growth = 3\ngrow_from = \"y_min\""),
       {},
       {":25:", "region[0].spacing_growth = 3", "must be in [1, 2]"}},
      {"velocity_and_velocity_radial",
       good_deck_with("velocity = [2.0, 0.0]",
                      "velocity = [2.0, 0.0]\nvelocity_radial = {u0 = 1.0, r0 = 0.1, centre = "
                      "[0.5, 0.25]}"),
       {},
       {":27:", "region[0].velocity = [ 2.0, 0.0 ]", "either velocity or velocity_radial"}},
      {"velocity_radial_without_r0",
       good_deck_with("velocity = [2.0, 0.0]", "velocity_radial = {u0 = 1.0, centre = [0.5, 0.25]}"),
       {},
       {":27:", "region[0].velocity_radial.r0: missing required key"}},
      {"velocity_radial_unknown_key",
       good_deck_with("velocity = [2.0, 0.0]",
                      "velocity_radial = {u0 = 1.0, r0 = 0.1, centre = [0.5, 0.25], v0 = 1.0}"),
       {},
       {":27:", "unknown key 'region[0].velocity_radial.v0'"}},
      {"velocity_radial_centre_on_a_particle",
       good_deck_with("velocity = [2.0, 0.0]",
                      "velocity_radial = {u0 = 1.0, r0 = 0.1, centre = [0.05, 0.05]}"),
       {},
       {":27:", "region[0].velocity_radial", "lies at the centre (0.05, 0.05)"}},
  };
}

class BrokenDeckTest : public testing::TestWithParam<BrokenDeck> {};

TEST_P(BrokenDeckTest, ReportsKeyAndLine) {
  const BrokenDeck& deck = GetParam();
  const auto path = deck.text.empty()
                        ? std::filesystem::path(testing::TempDir()) / (deck.name + ".toml")
                        : write_deck(deck.name, deck.text);
  try {
    load_deck(path, deck.overrides);
    FAIL() << "no error for " << deck.name;
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const auto& fragment : deck.expected)
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "message: " << message << "\nexpected: " << fragment;
  }
}

INSTANTIATE_TEST_SUITE_P(Deck, BrokenDeckTest, testing::ValuesIn(broken_decks()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace tessera
