// The `tessera` command as a user meets it: exit statuses, messages, the files a run writes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "cli_runner.hpp"
#include "tessera/io/checkpoint.hpp"
#include "tessera/io/snapshot.hpp"

namespace {

namespace fs = std::filesystem;

using tessera::testing_cli::Result;
using tessera::testing_cli::slurp;
using tessera::testing_cli::test_directory;

Result tessera(const std::string& args) { return tessera::testing_cli::run_tessera(args); }

fs::path scratch(const std::string& name) {
  const fs::path p = test_directory() / name;
  fs::remove_all(p);
  return p;
}

const std::string kSod = std::string(TESSERA_SOURCE_DIR) + "/examples/sod.toml";

TEST(Cli, RunWritesHistorySnapshotsIndexAndPicture) {
  const fs::path out = scratch("sod");
  const Result r = tessera("run " + kSod + " -o " + out.string() +
                           " --set run.end_time=0.02 --set output.snapshot_interval=0.01");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("done:"), std::string::npos);
  const std::string history = slurp(out / "history.csv");
  EXPECT_EQ(history.rfind("step,time,dt,mass,momentum_x,momentum_y,kinetic_energy,"
                          "internal_energy,total_energy", 0), 0u);
  for (const char* f : {"snapshot_00000.h5", "snapshot_00001.h5", "snapshot_00002.h5",
                        "snapshots.xdmf", "density.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "snapshot_00003.h5"));

  const fs::path csv = out / "particles.csv";
  const Result e = tessera("export " + (out / "snapshot_00002.h5").string() + " --csv " + csv.string());
  ASSERT_EQ(e.status, 0) << e.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  for (const char* column : {"x", "y", "material", "mass", "density", "u", "v", "pressure",
                             "internal_energy"})
    EXPECT_NE(("," + header + ",").find(std::string(",") + column + ","), std::string::npos) << column;
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 2000);
}

TEST(Cli, BadDeckKeyIsOneMessageAndStatusTwo) {
  const Result r = tessera("run " + kSod + " -o " + scratch("bad").string() + " --set run.cfll=0.3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cfll"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(scratch("bad")));
}

TEST(Cli, OutOfRangeValueNamesTheRange) {
  const Result r = tessera("check " + kSod + " --set run.cfl=1.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("run.cfl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(0, 1]"), std::string::npos) << r.err;
}

TEST(Cli, MissingFilesAreStatusTwo) {
  EXPECT_EQ(tessera("run /nonexistent/deck.toml").status, 2);
  const Result r = tessera("export /nonexistent/snap.h5 --csv /tmp/x.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/snap.h5"), std::string::npos) << r.err;
}

TEST(Cli, UnknownCommandIsStatusTwo) {
  EXPECT_EQ(tessera("frobnicate").status, 2);
  EXPECT_EQ(tessera("").status, 2);
}

TEST(Cli, CheckCountsParticlesPerMaterial) {
  const Result r = tessera("check " + kSod);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2000 particles"), std::string::npos) << r.out;
}

// The low-velocity impact's probes sit on the symmetry axis, between two rows of particles:
// check says which particle each follows, how far away, and which other was as near.
TEST(Cli, CheckSaysWhichParticleEachProbeFollows) {
  const Result r = tessera("check " + std::string(TESSERA_SOURCE_DIR) + "/examples/lv_impact.toml");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("probe 'point_1' at (0.0088125, 0) m follows particle id"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.000258 m away"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("as near: particle id"), std::string::npos) << r.out;
}

// A projectile at half the spacing of the target and of the void beside it: its first cells hold
// 4.8 % more mass than density x its area (docs/method.md, "Initial masses"), and check and run
// both say so, naming the material and what to change; the example as given (one spacing, the
// lattices lined up) warns of nothing, nor does the target.
TEST(Cli, AMaterialWhoseCellsDepartFromItsLatticeIsWarnedOf) {
  const std::string deck = std::string(TESSERA_SOURCE_DIR) + "/examples/lv_impact.toml";
  Result r = tessera("check " + deck);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  const std::string finer = " --set 'region[2].spacing=0.00025'";
  r = tessera("check " + deck + finer);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("warning: material 'projectile' holds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4.8 % more mass than its regions give it (0.175078 against 0.1671 kg/m"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Give the regions it touches its spacing"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("material 'target' holds"), std::string::npos) << r.out;
  r = tessera("run " + deck + finer + " --set run.end_time=1e-9 --quiet -o " +
              scratch("finer_projectile").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("tessera: warning: material 'projectile' holds"), std::string::npos) << r.err;
}

TEST(Cli, RunThatCannotReachItsEndTimeIsStatusThree) {
  const fs::path out = scratch("short");
  const Result r = tessera("run " + kSod + " -o " + out.string() + " --set run.max_steps=3");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("run.max_steps = 3"), std::string::npos) << r.err;
  // The summary of the run up to the failure, as a finished run prints it.
  EXPECT_NE(r.out.find("failed: 3 steps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("total energy change"), std::string::npos) << r.out;
  // What was written until then is whole: the history has its header and four rows.
  std::ifstream in(out / "history.csv");
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 5);
}

// The rolling checkpoint by wall time: with an interval shorter than any step, a run that then
// fails (run.max_steps) has the checkpoint of its last step to continue from; by default (ten
// minutes) and with no interval by simulated time, a run of a second writes none before its end.
TEST(Cli, CheckpointsFollowTheWallClockInterval) {
  const fs::path every_step = scratch("wall_checkpoints");
  const fs::path by_default = scratch("no_wall_checkpoints");
  Result r = tessera("run " + kSod + " -o " + every_step.string() +
                     " --set run.max_steps=3 --set output.checkpoint_wall_interval=1e-9");
  EXPECT_EQ(r.status, 3) << r.err;
  ASSERT_TRUE(fs::exists(every_step / "checkpoint.h5"));
  EXPECT_EQ(tessera::read_checkpoint(every_step / "checkpoint.h5").simulation.counters.steps, 3);
  r = tessera("run " + kSod + " -o " + by_default.string() + " --set run.max_steps=3");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_FALSE(fs::exists(by_default / "checkpoint.h5"));
}

// The particle fields of two snapshots agree bit for bit.
void expect_identical_particles(const fs::path& a, const fs::path& b) {
  const tessera::SnapshotData x = tessera::read_snapshot(a), y = tessera::read_snapshot(b);
  EXPECT_EQ(x.step, y.step);
  EXPECT_EQ(std::memcmp(&x.time, &y.time, sizeof(double)), 0);
  const auto same = [](const auto& p, const auto& q) {
    return p.size() == q.size() &&
           std::memcmp(p.data(), q.data(), p.size() * sizeof(p.front())) == 0;
  };
  const tessera::Particles &p = x.particles, &q = y.particles;
  for (const auto member :
       {&tessera::Particles::x, &tessera::Particles::y, &tessera::Particles::u,
        &tessera::Particles::v, &tessera::Particles::mass, &tessera::Particles::density,
        &tessera::Particles::internal_energy, &tessera::Particles::pressure,
        &tessera::Particles::sound_speed, &tessera::Particles::deviatoric_xx,
        &tessera::Particles::deviatoric_yy, &tessera::Particles::deviatoric_xy,
        &tessera::Particles::plastic_strain})
    EXPECT_TRUE(same(p.*member, q.*member));
  EXPECT_TRUE(same(p.material, q.material));
  EXPECT_TRUE(same(p.is_void, q.is_void));
  EXPECT_TRUE(same(x.volume_error, y.volume_error));
}

// Run to T; run to T/2 and restart from its checkpoint to T: the same bits, the same history.
// Rebuilding every third step makes the checkpoint fall between rebuilds, on a convected mesh.
void expect_restart_bit_for_bit(const std::string& name, const std::string& deck, double end) {
  const fs::path straight = scratch(name + "_straight"), resumed = scratch(name + "_resumed");
  const std::string half = fmt::format(" --set run.end_time={}", 0.5 * end);
  const std::string full = fmt::format(" --set run.end_time={}", end);
  Result r = tessera("run " + deck + full + " -o " + straight.string());
  ASSERT_EQ(r.status, 0) << r.err;
  r = tessera("run " + deck + half + " -o " + resumed.string());
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(resumed / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(resumed / "snapshot_00002.h5"));
  r = tessera("run " + deck + full + " -o " + resumed.string() + " --restart " +
              (resumed / "checkpoint.h5").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
  ASSERT_TRUE(fs::exists(resumed / "snapshot_00002.h5"));
  EXPECT_FALSE(fs::exists(resumed / "snapshot_00003.h5"));
  expect_identical_particles(straight / "snapshot_00002.h5", resumed / "snapshot_00002.h5");
  EXPECT_EQ(slurp(straight / "history.csv"), slurp(resumed / "history.csv"));
  EXPECT_EQ(slurp(straight / "snapshots.xdmf"), slurp(resumed / "snapshots.xdmf"));
}

TEST(Cli, RestartContinuesBitForBit) {
  expect_restart_bit_for_bit("walls",
                             kSod + " --quiet --set run.mesh_rebuild_every=3" +
                                 " --set output.snapshot_interval=0.01",
                             0.02);
}

// The same with an outflow and a periodic pair: the gas (Toro's test 3 on a coarse lattice)
// starts leaving after the checkpoint, and what left (history.csv) continues exactly.
TEST(Cli, RestartWithOutflowAndPeriodicSidesContinuesBitForBit) {
  expect_restart_bit_for_bit(
      "boundaries",
      kSod + " --quiet --set run.mesh_rebuild_every=3 --set output.snapshot_interval=0.012" +
          " --set region[0].pressure=1000.0 --set region[1].density=1.0" +
          " --set region[1].pressure=0.01 --set region[0].spacing=0.01" +
          " --set region[1].spacing=0.01 --set domain.y_max=0.04 --set region[0].y_max=0.04" +
          " --set region[1].y_max=0.04" +
          " --set 'domain.boundaries.x_max=\"outflow\"'" +
          " --set 'domain.boundaries.y_min=\"periodic\"'" +
          " --set 'domain.boundaries.y_max=\"periodic\"'",
      0.024);
  const std::string history = slurp(test_directory() / "boundaries_straight" / "history.csv");
  EXPECT_NE(history.find("mass_out_x_max"), std::string::npos);
}

// A checkpoint continued with a different problem (here a finer lattice) is refused with a
// message; changing only the end time is a continuation (the bit-for-bit tests above).
// With strength and void: the paper's low-velocity impact (4,800 particles), rebuilt every
// third step, through the first contact; plastic work and the void's population continue too.
TEST(Cli, RestartWithStrengthAndVoidContinuesBitForBit) {
  expect_restart_bit_for_bit("strength_void",
                             std::string(TESSERA_SOURCE_DIR) + "/examples/lv_impact.toml --quiet" +
                                 " --set run.mesh_rebuild_every=3" +
                                 " --set output.snapshot_interval=0.2e-6" +
                                 " --set output.history_interval=0.02e-6",
                             0.4e-6);
  const std::string history = slurp(test_directory() / "strength_void_straight" / "history.csv");
  EXPECT_NE(history.find("plastic_work"), std::string::npos);
}

TEST(Cli, RestartWithADifferentProblemIsStatusTwo) {
  const fs::path out = scratch("other_problem");
  Result r = tessera("run " + kSod + " --quiet --set run.end_time=0.002 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  r = tessera("run " + kSod + " --quiet --set run.end_time=0.004 --set region[1].spacing=0.0025 -o " +
              out.string() + " --restart " + (out / "checkpoint.h5").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("was written by a run of a different problem"), std::string::npos) << r.err;
}

TEST(Cli, RestartFromAFileThatIsNotACheckpointIsStatusTwo) {
  const fs::path out = scratch("not_checkpoint");
  const Result r = tessera("run " + kSod + " -o " + out.string() + " --restart " + kSod);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not a readable Tessera checkpoint"), std::string::npos) << r.err;
}

// SIGTERM: the run finishes its step, writes a checkpoint and a snapshot, exits 128 + 15.
TEST(Cli, SigtermWritesCheckpointAndExits143) {
  const fs::path out = scratch("terminated");
  fs::create_directories(out.parent_path());
  const std::string command = "timeout --preserve-status -s TERM 3 " +
                              std::string(TESSERA_BINARY) + " run " + kSod + " --quiet -o " +
                              out.string() + " --set run.end_time=100 2>" +
                              (out.string() + ".err");
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 143) << slurp(out.string() + ".err");
  // The command that continues it: the same deck, directory and overrides, whole.
  const std::string err = slurp(out.string() + ".err");
  const std::string expected = "tessera run " + kSod + " -o " + out.string() +
                               " --set run.end_time=100 --quiet --restart " +
                               (out / "checkpoint.h5").string();
  EXPECT_NE(err.find(expected), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(out / "checkpoint.h5"));
  EXPECT_TRUE(fs::exists(out / "stopped_snapshot.h5"));
}

// Health check: a timestep floor above the CFL step stops at the first step with status 3,
// naming the particle and the step, and leaves the failing state for inspection.
TEST(Cli, TimestepBelowTheFloorIsStatusThreeAndSavesTheState) {
  const fs::path out = scratch("floor");
  const Result r = tessera("run " + kSod + " -o " + out.string() + " --set run.dt_min=1");
  EXPECT_EQ(r.status, 3);
  for (const char* words : {"step 1,", "run.dt_min", "particle ", "material '", "size ",
                            "signal speed", "approach speed", "failure_snapshot.h5"})
    EXPECT_NE(r.err.find(words), std::string::npos) << words << "\n" << r.err;
  EXPECT_TRUE(fs::exists(out / "failure_snapshot.h5"));
  EXPECT_TRUE(fs::exists(out / "failure_checkpoint.h5"));
  EXPECT_EQ(tessera::read_snapshot(out / "failure_snapshot.h5").particles.size(), 2000u);
}

// The report names what sets the step: gas at an absurd speed into a wall closes on the wall's
// image at twice that speed, far above its sound speed, and the message says the approach, not
// the waves, sets the step (issue 8: a message gave only the signal speed beside dt = 1e-18 s).
TEST(Cli, AStepSetByTheApproachSpeedSaysSo) {
  const fs::path out = scratch("approach");
  const Result r = tessera("run " + kSod + " -o " + out.string() +
                           " --set region[0].velocity=[1e200,0.0]");
  EXPECT_EQ(r.status, 3);
  for (const char* words : {"run.dt_min", "approach speed 2e+200 m/s", "the approach, not the waves"})
    EXPECT_NE(r.err.find(words), std::string::npos) << words << "\n" << r.err;
}

// Health check: a CFL step that falls below run.dt_collapse of the run's largest stops the run
// (a crawl at a collapsed step would otherwise look like a hang). Sod's CFL step falls to about
// half its first as the waves form, so a limit of 0.6 stops it in its first steps.
TEST(Cli, CollapsingTimestepIsStatusThreeAndNamesTheLimit) {
  const fs::path out = scratch("collapse");
  const Result r = tessera("run " + kSod + " -o " + out.string() + " --set run.dt_collapse=0.6");
  EXPECT_EQ(r.status, 3);
  for (const char* words : {"collapsed to", "of the run's largest", "run.dt_collapse = 0.6",
                            "particle ", "failure_snapshot.h5"})
    EXPECT_NE(r.err.find(words), std::string::npos) << words << "\n" << r.err;
  const Result fine = tessera("run " + kSod + " -o " + scratch("no_collapse").string() +
                              " --set run.end_time=0.02 --quiet");
  EXPECT_EQ(fine.status, 0) << fine.err;  // the default (1e-6) leaves a healthy run alone
}

TEST(Cli, ProgressLinesOnStderrAndSummaryOnStdout) {
  const fs::path out = scratch("progress");
  const Result r = tessera("run " + kSod + " -o " + out.string() + " --set run.end_time=0.005");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("ETA"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "not a terminal: plain lines";
  for (const char* words : {"steps", "mesh rebuilds", "particle-steps/s", "total energy change",
                            "largest surface volumetric error"})
    EXPECT_NE(r.out.find(words), std::string::npos) << words << "\n" << r.out;
}

// The summary's wall time by phase: every phase's seconds, non-negative, adding up (with the
// outputs and set-up) to the run's wall time as printed, and at least one mesh built per
// rebuild.
TEST(Cli, SummarySaysWhereTheWallTimeWent) {
  const Result r = tessera("run " + kSod + " -o " + scratch("phases").string() +
                           " --set run.end_time=0.02 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch done, phases;
  ASSERT_TRUE(std::regex_search(r.out, done, std::regex(R"((\d+) mesh rebuilds.*?([\d.]+) s wall)")))
      << r.out;
  const std::string numbers = R"(([\d.e+-]+))";
  const std::regex phase_line(
      "wall time by phase \\[s\\]: timestep " + numbers + ", face classes and gradient weights " +
      numbers + ", hydro " + numbers + ", deviatoric " + numbers + ", equation of state " + numbers +
      ", motion " + numbers + ", inflow and outflow " + numbers + ", convected mesh " + numbers +
      ", rebuilds " + numbers + " \\((\\d+) meshes built, (\\d+) afresh\\); outputs and set-up " +
      numbers);
  ASSERT_TRUE(std::regex_search(r.out, phases, phase_line)) << r.out;
  double sum = 0.0;
  for (int k : {1, 2, 3, 4, 5, 6, 7, 8, 9, 12}) {
    const double seconds = std::stod(phases[k].str());
    EXPECT_GE(seconds, 0.0) << k;
    sum += seconds;
  }
  const double wall = std::stod(done[2].str());
  EXPECT_NEAR(sum, wall, 0.01 * wall + 0.05);  // each figure printed to 3 digits
  EXPECT_GE(std::stol(phases[10].str()), std::stol(done[1].str()));
  EXPECT_GE(std::stol(phases[10].str()), std::stol(phases[11].str()));
  // What called for the rebuilds: the four causes add up to the run's rebuilds, less the first
  // mesh (built before the first step, and counted among them).
  std::smatch causes;
  ASSERT_TRUE(std::regex_search(
      r.out, causes,
      std::regex(R"(rebuilds in this run: (\d+) scheduled \(run.mesh_rebuild_every\), (\d+) on a )"
                 R"(tangled convected mesh, (\d+) for crushed void, (\d+) after particles came or went)")))
      << r.out;
  long rebuilds = 0;
  for (int k = 1; k <= 4; ++k) rebuilds += std::stol(causes[k].str());
  EXPECT_EQ(rebuilds + 1, std::stol(done[1].str()));
}

}  // namespace
