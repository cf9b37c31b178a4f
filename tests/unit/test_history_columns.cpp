// history.csv's per-material energies (issue 9 item 2): each material's kinetic and internal
// energy, the void's apart; over the materials they add up to the totals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "tessera/core/error.hpp"
#include "tessera/diagnostics/material_energies.hpp"
#include "tessera/diagnostics/totals.hpp"
#include "tessera/io/history_columns.hpp"
#include "tessera/run/run_problem.hpp"
#include "tessera/setup/deck.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

MaterialTable three_materials(const char* third = "void") {
  MaterialTable table;
  for (const char* name : {"projectile", "target", third}) {
    Material m;
    m.name = name;
    table.push_back(m);
  }
  return table;
}

// Two material particles of each of two materials and two void particles.
Particles sample() {
  Particles p;
  p.add(0.0, 0.0, 3.0, 4.0, 2.0, 1.0, 10.0, 0, false);  // KE 25, IE 20
  p.add(1.0, 0.0, 1.0, 0.0, 4.0, 1.0, 0.5, 1, false);   // KE 2, IE 2
  p.add(2.0, 0.0, 0.0, 2.0, 1.0, 1.0, 3.0, 0, false);   // KE 2, IE 3
  p.add(3.0, 0.0, 2.0, 0.0, 1.0, 1.0, 7.0, 2, true);    // void: KE 2, IE 7
  p.add(4.0, 0.0, 0.0, 1.0, 2.0, 1.0, 1.0, 2, true);    // void: KE 1, IE 2
  return p;
}

TEST(MaterialEnergies, SumsEachMaterialAndTheVoidApart) {
  MaterialEnergies energies(3);
  energies.compute(sample());
  EXPECT_DOUBLE_EQ(energies.material(0).kinetic, 27.0);
  EXPECT_DOUBLE_EQ(energies.material(0).internal, 23.0);
  EXPECT_DOUBLE_EQ(energies.material(1).kinetic, 2.0);
  EXPECT_DOUBLE_EQ(energies.material(1).internal, 2.0);
  EXPECT_DOUBLE_EQ(energies.material(2).kinetic, 0.0);  // its particles are all void
  EXPECT_DOUBLE_EQ(energies.void_particles().kinetic, 3.0);
  EXPECT_DOUBLE_EQ(energies.void_particles().internal, 9.0);
  const Totals totals = compute_totals(sample());  // the void is not in the totals
  EXPECT_DOUBLE_EQ(totals.kinetic_energy, 29.0);
  EXPECT_DOUBLE_EQ(totals.internal_energy, 25.0);
  energies.compute(sample());  // a second call starts again from zero
  EXPECT_DOUBLE_EQ(energies.material(0).kinetic, 27.0);
}

TEST(HistoryColumns, MaterialsOfMatterThenTheVoid) {
  const HistoryColumns columns(three_materials(), sample(), {}, Domain{});
  EXPECT_EQ(columns.names(),
            (std::vector<std::string>{"plastic_work", "max_volume_error_surface",
                                      "kinetic_energy_projectile", "internal_energy_projectile",
                                      "kinetic_energy_target", "internal_energy_target",
                                      "kinetic_energy_void", "internal_energy_void"}));
}

TEST(HistoryColumns, NoVoidNoVoidColumns) {
  Particles p = sample();
  p.resize(3);
  const HistoryColumns columns(three_materials(), p, {}, Domain{});
  EXPECT_EQ(columns.names().size(), 6u);
  EXPECT_EQ(columns.names().back(), "internal_energy_target");
}

TEST(HistoryColumns, AnInflowOfMatterGivesItsMaterialColumns) {
  Particles p = sample();
  p.resize(3);
  InflowSpec inflow;
  inflow.material = 2;
  inflow.is_void = false;
  const HistoryColumns columns(three_materials("gas"), p, {inflow}, Domain{});
  EXPECT_EQ(columns.names().back(), "internal_energy_gas");
}

TEST(HistoryColumns, FillSetsTheValuesInColumnOrder) {
  HistoryColumns columns(three_materials(), sample(), {}, Domain{});
  HistoryRow row;
  columns.fill(row, sample(), 1.5, 0.25, BoundaryFlow{});
  ASSERT_EQ(row.extra.size(), columns.names().size());
  const std::vector<double> expected = {1.5, 0.25, 27.0, 23.0, 2.0, 2.0, 3.0, 9.0};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(row.extra[k].name, columns.names()[k]);
    EXPECT_DOUBLE_EQ(row.extra[k].value, expected[k]) << row.extra[k].name;
  }
  const double* first = &row.extra[0].value;
  columns.fill(row, sample(), 2.0, 0.5, BoundaryFlow{});  // the second row reuses the first's columns
  EXPECT_EQ(&row.extra[0].value, first);
  EXPECT_DOUBLE_EQ(row.extra[0].value, 2.0);
}

TEST(HistoryColumns, EachOutflowSideCountsWhatLeftThroughIt) {
  Domain domain;
  domain.boundary[static_cast<int>(Side::x_max)] = BoundaryKind::outflow;
  domain.boundary[static_cast<int>(Side::y_min)] = BoundaryKind::periodic;
  domain.boundary[static_cast<int>(Side::y_max)] = BoundaryKind::periodic;
  HistoryColumns columns(three_materials(), sample(), {}, domain);
  const std::vector<std::string> tail(columns.names().end() - 4, columns.names().end());
  EXPECT_EQ(tail, (std::vector<std::string>{"mass_out_x_max", "momentum_x_out_x_max",
                                            "momentum_y_out_x_max", "energy_out_x_max"}));
  BoundaryFlow flow;
  flow.mass[static_cast<int>(Side::x_max)] = 0.5;
  flow.energy[static_cast<int>(Side::x_max)] = 7.0;
  HistoryRow row;
  columns.fill(row, sample(), 0.0, 0.0, flow);
  EXPECT_EQ(row.extra[row.extra.size() - 4].value, 0.5);
  EXPECT_EQ(row.extra.back().value, 7.0);
}

TEST(HistoryColumns, MatterNamedVoidOrANameWithACommaIsAnInputError) {
  MaterialTable table = three_materials("gas");
  table[0].name = "void";  // makes non-void particles, and the problem has void
  EXPECT_THROW(HistoryColumns(table, sample(), {}, Domain{}), InputError);
  table[0].name = "a,b";
  EXPECT_THROW(HistoryColumns(table, sample(), {}, Domain{}), InputError);
}

// A small two-material impact with void around (a few hundred particles, 60 steps): every row
// of history.csv has the per-material columns summing to the totals to round-off.
constexpr const char* kImpactDeck = R"(
[run]
end_time = 0.3e-6
cfl = 0.3
mesh_rebuild_every = 1
[domain]
x_min = 0.0
x_max = 0.008
y_min = -0.004
y_max = 0.004
[[material]]
name = "projectile"
library = "aluminium"
[[material]]
name = "target"
library = "aluminium"
[[material]]
name = "void"
eos = "stiffened_gas"
reference_density = 2785.0
bulk_sound_speed = 5328.0
gruneisen_gamma = 2.0
hugoniot_slope = 1.338
[[region]]
material = "void"
void = true
shape = "rectangle"
x_min = 0.0
x_max = 0.008
y_min = -0.004
y_max = 0.004
spacing = 0.0004
density = 2785.0
internal_energy = 0.0
[[region]]
material = "target"
shape = "rectangle"
x_min = 0.0032
x_max = 0.0072
y_min = -0.0032
y_max = 0.0032
spacing = 0.0004
density = 2785.0
pressure = 0.0
[[region]]
material = "projectile"
shape = "rectangle"
x_min = 0.0008
x_max = 0.0032
y_min = -0.0016
y_max = 0.0016
spacing = 0.0004
density = 2785.0
pressure = 0.0
velocity = [400.0, 0.0]
[output]
history_interval = 0.0
)";

std::vector<std::map<std::string, double>> read_history(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, double> row;
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t k = 0; k < header.size() && std::getline(cells, cell, ','); ++k)
      row[header[k]] = std::stod(cell);
    rows.push_back(row);
  }
  return rows;
}

TEST(HistoryColumns, PerMaterialEnergiesSumToTheTotalsInARun) {
  const fs::path dir =
      fs::temp_directory_path() / ("tessera_history_columns_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "impact.toml") << kImpactDeck;
  std::ostringstream log;
  run_problem(load_deck(dir / "impact.toml", {}), dir / "out", log);
  const auto rows = read_history(dir / "out" / "history.csv");
  ASSERT_GT(rows.size(), 10u);
  bool void_moved = false;
  for (const auto& row : rows) {
    for (const char* kind : {"kinetic_energy", "internal_energy"}) {
      const std::string k = kind;
      ASSERT_TRUE(row.count(k + "_projectile") && row.count(k + "_target") && row.count(k + "_void"));
      const double sum = row.at(k + "_projectile") + row.at(k + "_target");
      EXPECT_NEAR(sum, row.at(k), 1e-12 * row.at("total_energy")) << k << " at step " << row.at("step");
    }
    EXPECT_NEAR(row.at("kinetic_energy") + row.at("internal_energy"), row.at("total_energy"),
                1e-12 * row.at("total_energy"));
    void_moved = void_moved || row.at("kinetic_energy_void") > 0.0;
  }
  // The impact did something: energy went from the projectile into the target.
  EXPECT_GT(rows.back().at("internal_energy_target"), 0.0);
  EXPECT_LT(rows.back().at("kinetic_energy_projectile"), rows.front().at("kinetic_energy_projectile"));
  EXPECT_TRUE(void_moved);  // the void's columns are its own: they are not in the totals
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera
