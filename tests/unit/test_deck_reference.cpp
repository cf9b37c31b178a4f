// The deck reference (docs/decks.md) is kept in step with the parser: every key the parser
// asks for while reading every example deck, a deck using every option, and the materials
// library is documented; and every example deck validates.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "tessera/setup/deck.hpp"
#include "tessera/setup/deck_reader.hpp"
#include "tessera/setup/material_library.hpp"
#include "tessera/setup/materials_from_deck.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

// Every key and every choice of shape, lattice, EOS and velocity; the Osborne material and the
// library materials with overrides of a field and a strength field.
constexpr const char* kEveryOptionDeck = R"([run]
end_time = 1e-6
cfl = 0.3
mesh_rebuild_every = 2
reconstruction = "first_order"
riemann_solver = "dukowicz"
max_steps = 1000
dt_max_growth = 1.2
dt_initial = 1e-9
dt_min = 1e-15

[domain]
x_min = -0.01
x_max = 0.01
y_min = -0.01
y_max = 0.01

[domain.boundaries]
x_min = "wall"
x_max = "outflow"
y_min = "wall"
y_max = "wall"

[[material]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4
hugoniot_slope = 1.2
source = "a test"

[[material]]
name = "wax"
eos = "stiffened_gas"
reference_density = 900.0
bulk_sound_speed = 2000.0
gruneisen_gamma = 1.5
specific_heat = 2100.0
room_temperature = 300.0
hugoniot_slope = 1.5
min_pressure = -1e8

[material.strength]
model = "elastic_perfectly_plastic"
shear_modulus = 1e9
yield_stress = 1e7
yield_criterion = "plane_strain_von_mises"

[[material]]
name = "be"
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

[[material]]
name = "target"
library = "aluminium"
gruneisen_gamma = 2.1

[material.strength]
yield_stress = 2.9e8

[material.failure]
spall_strength = 1.2e9
principal_stress_limit = 1.5e9

[[region]]
material = "gas"
shape = "rectangle"
x_min = -0.01
x_max = 0.01
y_min = -0.01
y_max = 0.01
lattice = "square"
spacing = 0.001
spacing_growth = 1.1
grow_from = "y_min"
density = 1.0
pressure = 1e5

[[region]]
material = "wax"
shape = "circle"
centre = [0.005, 0.005]
radius = 0.002
lattice = "hexagonal"
spacing = 0.0005
jitter = 0.1
density = 900.0
internal_energy = 0.0
velocity = [10.0, 0.0]

[[region]]
material = "be"
shape = "annulus"
centre = [-0.004, -0.004]
inner_radius = 0.002
outer_radius = 0.003
lattice = "rings"
n_rings = 2
n_per_ring = 32
ring_rotation = 0.5
density = 1845.0
internal_energy = 0.0
velocity_radial = {u0 = -100.0, r0 = 0.002, centre = [-0.004, -0.004]}

[[region]]
material = "target"
shape = "polygon"
vertices = [[0.001, -0.008], [0.008, -0.008], [0.008, -0.002]]
spacing = 0.0005
density = 2785.0
pressure = 0.0

[[inflow]]
wall = "y_max"
from = -0.005
to = 0.005
speed = 100.0
spacing = 0.001
material = "gas"
void = false
density = 1.0
internal_energy = 2.5e5

[void]
motion = "paper"
volume_error_gain = 10.0
flow_time = 1e-6
remove_fraction = 0.2
split_ratio = 5.0

[output]
history_interval = 1e-8
snapshot_interval = 1e-7
checkpoint_interval = 5e-7
checkpoint_wall_interval = 300.0
)";

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<fs::path> example_decks() {
  std::vector<fs::path> decks;
  for (const auto& entry : fs::directory_iterator(fs::path(TESSERA_SOURCE_DIR) / "examples"))
    if (entry.path().extension() == ".toml") decks.push_back(entry.path());
  std::sort(decks.begin(), decks.end());
  return decks;
}

TEST(DeckReference, EveryExampleDeckValidates) {
  const auto decks = example_decks();
  ASSERT_FALSE(decks.empty());
  for (const fs::path& deck : decks) {
    SCOPED_TRACE(deck.string());
    Problem problem;
    EXPECT_NO_THROW(problem = load_deck(deck));
    EXPECT_GT(problem.particles.size(), 0u);
  }
}

TEST(DeckReference, DeckUsingEveryOptionLoads) {
  const fs::path path = fs::path(testing::TempDir()) / "every_option.toml";
  std::ofstream(path) << kEveryOptionDeck;
  const Problem problem = load_deck(path);
  ASSERT_EQ(problem.materials.size(), 4u);
  EXPECT_EQ(problem.materials[3].eos->name(), "stiffened_gas");
  EXPECT_DOUBLE_EQ(problem.materials[3].strength->yield_stress({2785.0, 0.0, 0.0, 0.0}), 2.9e8);
  ASSERT_EQ(problem.run.inflow.size(), 1u);
  EXPECT_EQ(problem.run.inflow[0].wall, Side::y_max);
  EXPECT_DOUBLE_EQ(problem.run.inflow[0].speed, 100.0);
  EXPECT_EQ(problem.run.void_control.motion, VoidMotion::paper);
  EXPECT_DOUBLE_EQ(problem.run.void_control.remove_fraction, 0.2);
  EXPECT_DOUBLE_EQ(problem.run.void_control.split_ratio, 5.0);
  EXPECT_DOUBLE_EQ(problem.output.checkpoint_interval, 5e-7);
  EXPECT_DOUBLE_EQ(problem.output.checkpoint_wall_interval, 300.0);
}

// A key is documented when docs/decks.md shows it as `key`, or a table as `[key]`,
// `[[key]]` or `[parent.key]` (library entries' sub-tables are read under their entry's name).
bool documented(const std::string& reference, const std::string& key_path) {
  const std::string key = key_path.substr(key_path.rfind('.') + 1);
  const std::regex table_header("`\\[\\[?([A-Za-z_]+\\.)*" + key + "\\]\\]?`");
  return reference.find("`" + key + "`") != std::string::npos ||
         std::regex_search(reference, table_header);
}

TEST(DeckReference, EveryKeyTheParserAcceptsIsDocumented) {
  for (const fs::path& deck : example_decks()) load_deck(deck);
  const fs::path path = fs::path(testing::TempDir()) / "every_option_keys.toml";
  std::ofstream(path) << kEveryOptionDeck;
  load_deck(path);
  summarize_material_library(load_material_library(material_library_path()));

  const std::string reference = read_text(fs::path(TESSERA_SOURCE_DIR) / "docs" / "decks.md");
  const std::set<std::string> keys = keys_asked_so_far();
  EXPECT_GT(keys.size(), 60u);
  for (const std::string& key : keys)
    EXPECT_TRUE(documented(reference, key)) << "docs/decks.md does not document `" << key << "`";
}

}  // namespace
}  // namespace tessera
