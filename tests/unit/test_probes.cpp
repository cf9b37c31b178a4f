// Lagrangian probes: [[probe]] decks, the particle a probe follows, probes.csv.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "tessera/core/error.hpp"
#include "tessera/io/probes.hpp"
#include "tessera/io/snapshot.hpp"
#include "tessera/run/run_problem.hpp"
#include "tessera/setup/deck.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::vector<std::string>> read_csv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    if (line.ends_with(',')) cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

class ProbeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("tessera_probes_" + std::to_string(::getpid()) + "_" + test->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The Sod deck with `probes` (TOML text) appended.
  fs::path sod_deck_with(const std::string& probes) {
    const fs::path deck = dir_ / "sod_probes.toml";
    std::ofstream(deck) << read_text(fs::path(TESSERA_SOURCE_DIR) / "examples/sod.toml") << "\n"
                        << probes;
    return deck;
  }

  fs::path dir_;
};

constexpr const char* kTwoProbes = R"(
[[probe]]
name = "contact"
position = [0.5, 0.025]
fields = ["u", "pressure", "density"]

[[probe]]
position = [0.8, 0.02]
fields = ["density", "stress_xx", "von_mises"]
)";

TEST_F(ProbeTest, DeckProbesAreParsed) {
  const Problem problem = load_deck(sod_deck_with(kTwoProbes));
  ASSERT_EQ(problem.output.probes.size(), 2u);
  const ProbeSpec& first = problem.output.probes[0];
  EXPECT_EQ(first.name, "contact");
  EXPECT_EQ(first.x, 0.5);
  EXPECT_EQ(first.y, 0.025);
  EXPECT_EQ(first.fields, (std::vector<std::string>{"u", "pressure", "density"}));
  EXPECT_EQ(problem.output.probes[1].name, "probe_1");
}

TEST_F(ProbeTest, UnknownFieldNamesTheKeyAndTheAllowedFields) {
  const fs::path deck = sod_deck_with("[[probe]]\nposition = [0.5, 0.02]\nfields = [\"u\", \"sigma\"]\n");
  try {
    load_deck(deck);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("probe[0].fields"), std::string::npos) << message;
    EXPECT_NE(message.find("'sigma'"), std::string::npos) << message;
    for (const char* allowed : {"stress_xx", "von_mises", "plastic_strain", "sound_speed"})
      EXPECT_NE(message.find(allowed), std::string::npos) << message;
  }
}

TEST_F(ProbeTest, BadProbesAreInputErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"[[probe]]\nposition = [1.5, 0.02]\nfields = [\"u\"]\n", "probe[0].position"},
      {"[[probe]]\nposition = [0.5, 0.02]\n", "probe[0].fields"},
      {"[[probe]]\nposition = [0.5, 0.02]\nfields = []\n", "probe[0].fields"},
      {"[[probe]]\nposition = [0.5, 0.02]\nfields = [\"u\", \"u\"]\n", "listed twice"},
      {"[[probe]]\nposition = [0.5, 0.02]\nfields = [\"u\"]\nname = \"a,b\"\n", "probe[0].name"},
      {"[[probe]]\nposition = [0.5, 0.02]\nfields = [\"u\"]\nfield = 1\n", "probe[0].field"},
      {"[[probe]]\nfields = [\"u\"]\n", "probe[0].position"},
      {"[probe]\nposition = [0.5, 0.02]\nfields = [\"u\"]\n", "array of tables [[probe]]"},
      {"[[probe]]\nname = \"a\"\nposition = [0.5, 0.02]\nfields = [\"u\"]\n"
       "[[probe]]\nname = \"a\"\nposition = [0.6, 0.02]\nfields = [\"v\"]\n",
       "already named 'a'"}};
  for (const auto& [probes, expected] : cases) {
    try {
      load_deck(sod_deck_with(probes));
      ADD_FAILURE() << "no error for\n" << probes;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
          << e.what() << "\nfor\n" << probes;
    }
  }
}

TEST_F(ProbeTest, ProbeFollowsTheNearestMaterialParticle) {
  Particles p;
  p.add(0.0, 0.0, 0, 0, 1, 1, 1, 0, false);
  p.add(1.0, 0.0, 0, 0, 1, 1, 1, 0, true);  // nearest, but void
  p.add(2.0, 0.0, 0, 0, 1, 1, 1, 0, false);
  EXPECT_EQ(nearest_material_particle(p, 0.9, 0.0), 0u);
  EXPECT_EQ(nearest_material_particle(p, 1.6, 0.0), 2u);
}

// The columns are the union of the probes' fields; a probe leaves the others empty.
TEST_F(ProbeTest, CsvColumnsAreTheUnionOfTheProbesFields) {
  Particles p;
  p.add(0.25, 0.5, 3.0, 4.0, 1.0, 2.0, 5.0, 0, false);
  p.pressure = {7.0};
  p.deviatoric_xx = {1.5};
  const fs::path path = dir_ / "probes.csv";
  {
    ProbeRecorder recorder(path, {{"a", 0.2, 0.5, {"u", "stress_xx"}}, {"b", 0.3, 0.5, {"density", "u"}}}, p);
    recorder.write(0.125, p);
  }
  EXPECT_EQ(read_text(path),
            "time,probe,x,y,u,stress_xx,density\n"
            "0.125,a,0.25,0.5,3,-5.5,\n"
            "0.125,b,0.25,0.5,3,,2\n");
}

TEST_F(ProbeTest, NoProbeWritesNoFile) {
  Particles p;
  p.add(0.25, 0.5, 3.0, 4.0, 1.0, 2.0, 5.0, 0, false);
  ProbeRecorder recorder(dir_ / "probes.csv", {}, p);
  recorder.write(0.0, p);
  EXPECT_FALSE(fs::exists(dir_ / "probes.csv"));
}

// A short Sod run: at the first and the last output time each probe's row is exactly its
// particle's position and values, as the snapshots hold them.
TEST_F(ProbeTest, RecordedPositionAndFieldsAreThoseOfTheFollowedParticle) {
  const Problem problem = load_deck(sod_deck_with(kTwoProbes),
                                    {"run.end_time=0.02", "output.history_interval=0.005",
                                     "output.snapshot_interval=0"});
  std::ostringstream log;
  run_problem(problem, dir_ / "out", log);

  const auto rows = read_csv(dir_ / "out/probes.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"time", "probe", "x", "y", "u", "pressure",
                                               "density", "stress_xx", "von_mises"}));
  ASSERT_EQ(rows.size(), 1u + 2u * 5u);  // t = 0, 0.005, 0.01, 0.015, 0.02; two probes

  const SnapshotData first = read_snapshot(dir_ / "out/snapshot_00000.h5");
  const SnapshotData last = read_snapshot(dir_ / "out/snapshot_00001.h5");
  const std::size_t followed[] = {nearest_material_particle(problem.particles, 0.5, 0.025),
                                  nearest_material_particle(problem.particles, 0.8, 0.02)};
  for (const auto& [snapshot, first_row] : {std::pair{&first, 1}, std::pair{&last, 9}}) {
    for (int k = 0; k < 2; ++k) {
      const auto& row = rows[first_row + k];
      const Particles& p = snapshot->particles;
      const std::size_t i = followed[k];
      ASSERT_EQ(row.size(), 9u);
      EXPECT_EQ(std::stod(row[0]), snapshot->time);
      EXPECT_EQ(row[1], k == 0 ? "contact" : "probe_1");
      EXPECT_EQ(std::stod(row[2]), p.x[i]);
      EXPECT_EQ(std::stod(row[3]), p.y[i]);
      if (k == 0) {
        EXPECT_EQ(std::stod(row[4]), p.u[i]);
        EXPECT_EQ(std::stod(row[5]), p.pressure[i]);
        EXPECT_EQ(row[7], "");
      } else {
        EXPECT_EQ(row[4], "");
        EXPECT_EQ(std::stod(row[7]), -p.pressure[i] + p.deviatoric_xx[i]);
        EXPECT_EQ(std::stod(row[8]), 0.0);  // a gas has no deviatoric stress
      }
      EXPECT_EQ(std::stod(row[6]), p.density[i]);
    }
  }
  // The contact probe moved with the gas.
  EXPECT_GT(last.particles.x[followed[0]], first.particles.x[followed[0]] + 1e-4);
}

}  // namespace
}  // namespace tessera
