// The validation report (docs/validation.md): each script's --report path and
// validation/report.py, on runs small enough for CI. The full runs are `make validate`.
//  - validation/shell_collapse.py runs a 4 x 64 shell (256 beryllium particles, 1,244 in all,
//    about 5 s) through the stop and its first elastic oscillation (to 190 us): the stopping
//    time, the radii as the median over that oscillation, sigma, Figs. 3-5 and the section;
//  - validation/hv_impact.py runs the aluminium impact for its first 0.04 us (44 steps, a few
//    seconds) and draws its Fig. 12 at 0.01-0.04 us: the figures of 1, 2 and 8 us are not
//    reached and must say so, and the steel case is listed as not run; its resolution study
//    runs the deck at a quarter of the paper's resolution (411 material particles) to 3 us;
//  - validation/report.py assembles the two sections with the low-velocity impact's missing:
//    pictures copied beside the document, links rewritten, what was not run listed;
//  - a run that fails is reported as failed (the steel impact stopped at its first step).
// validation/lv_impact.py --report is tested in test_lv_impact.cpp (its coarsest resolution).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "../unit/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using tessera::testing_cli::slurp;

const std::string kSource = TESSERA_SOURCE_DIR;

// A coarse version of examples/shell_collapse.toml: the shell in 4 rings of 64, void rings at
// the same 5 mm step inside and outside, lined up with the shell's.
const char* kTinyShell = R"(
[run]
end_time = 190e-6
cfl = 0.4
mesh_rebuild_every = 10

[domain]
x_min = -0.11
x_max = 0.11
y_min = -0.11
y_max = 0.11

[[material]]
name = "beryllium"
library = "beryllium"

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
shape = "annulus"
centre = [0.0, 0.0]
inner_radius = 0.100
outer_radius = 0.160
lattice = "rings"
n_rings = 12
n_per_ring = 64
ring_rotation = 0.5
density = 2785.0
internal_energy = 0.0

[[region]]
material = "void"
void = true
shape = "circle"
centre = [0.0, 0.0]
radius = 0.020
spacing = 0.005
density = 2785.0
internal_energy = 0.0

[[region]]
material = "void"
void = true
shape = "annulus"
centre = [0.0, 0.0]
inner_radius = 0.020
outer_radius = 0.040
lattice = "rings"
n_rings = 4
n_per_ring = 32
density = 2785.0
internal_energy = 0.0

[[region]]
material = "void"
void = true
shape = "annulus"
centre = [0.0, 0.0]
inner_radius = 0.040
outer_radius = 0.080
lattice = "rings"
n_rings = 8
n_per_ring = 64
ring_rotation = 0.5
density = 2785.0
internal_energy = 0.0

[[region]]
material = "beryllium"
shape = "annulus"
centre = [0.0, 0.0]
inner_radius = 0.080
outer_radius = 0.100
lattice = "rings"
n_rings = 4
n_per_ring = 64
density = 1845.0
internal_energy = 0.0
velocity_radial = {u0 = -1.0, r0 = 0.080, centre = [0.0, 0.0]}  # the script sets Table II's

[output]
history_interval = 1e-6
)";

struct Outcome {
  int status;
  std::string out, err;
};

Outcome script(const fs::path& dir, const std::string& arguments) {
  const std::string command = arguments + " >" + (dir / "stdout").string() + " 2>" +
                              (dir / "stderr").string();
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir / "stdout"), slurp(dir / "stderr")};
}

bool is_png(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string signature(8, '\0');
  in.read(signature.data(), 8);
  return in && signature == "\x89PNG\r\n\x1a\n";
}

#define EXPECT_HAS(text, what) EXPECT_NE((text).find(what), std::string::npos) << (what) << "\n" << (text)

TEST(ValidationReport, ShellScriptRunsATinyShellAndWritesItsSection) {
  const fs::path dir = tessera::testing_cli::test_directory();
  fs::remove_all(dir / "shell");
  std::ofstream(dir / "tiny_shell.toml") << kTinyShell;
  const Outcome r = script(dir, kSource + "/validation/shell_collapse.py --run --case 50 --deck " +
                                    (dir / "tiny_shell.toml").string() + " --out " +
                                    (dir / "shell").string() + " --tessera " + TESSERA_BINARY +
                                    " --report");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  // Table II's u0 was set: the initial kinetic energy is the paper's to the coarse lattice's 0.1 %.
  EXPECT_HAS(r.out, "u0 = 417.1 m/s), 4 rings x 64");
  std::smatch ke;
  ASSERT_TRUE(std::regex_search(r.out, ke, std::regex(R"(initial kinetic energy \[MJ/m\]\s+([0-9.]+))")))
      << r.out;
  EXPECT_NEAR(std::stod(ke[1]), 1.4401, 0.005);
  // The run covers the first elastic oscillation, so the radii are the paper's medians.
  EXPECT_HAS(r.out, "snapshots over the first elastic oscillation");
  EXPECT_HAS(r.out, "symmetry sigma, eq. (57)");
  const std::string section = slurp(dir / "shell" / "report.md");
  EXPECT_HAS(section, "## Beryllium shell collapse");
  EXPECT_HAS(section, "| 50 | 417.1 |");
  EXPECT_HAS(section, "r0' = 45 mm: **not run yet**");
  EXPECT_HAS(section, "r0' = 40 mm: **not run yet**");
  EXPECT_HAS(section, "wall time");
  EXPECT_HAS(section, "(Table V, eq. 57)");
  for (const char* figure : {"fig3_energies.png", "fig4_radii.png", "fig5_meshes.png"}) {
    EXPECT_TRUE(is_png(dir / "shell" / "figures" / figure)) << figure;
    EXPECT_HAS(section, std::string("](figures/") + figure + ")");
  }
  EXPECT_TRUE(fs::exists(dir / "shell" / "50" / "machine.txt"));
  EXPECT_TRUE(fs::exists(dir / "shell" / "50" / "radii.csv"));
}

TEST(ValidationReport, HighVelocityScriptReportsAShortRunHonestly) {
  const fs::path dir = tessera::testing_cli::test_directory();
  fs::remove_all(dir / "hv");
  const Outcome r = script(dir, kSource + "/validation/hv_impact.py --run --case al --out " +
                                    (dir / "hv").string() + " --tessera " + TESSERA_BINARY +
                                    " --set run.end_time=4e-8 --set output.snapshot_interval=1e-8"
                                    " --times 0.01 0.02 0.03 0.04 --resolutions 0.25 --report");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_HAS(r.out, "the run ends at 0.04 us");
  // The resolution study: the deck again with every spacing four times larger, to 3 us, so it
  // has the figures of 1 and 2 us that the short run above does not (the aluminium case has
  // none of 3 us: that is the steel projectile's focus).
  EXPECT_HAS(r.out, "resolution study (figures of 1, 2 and 3 us)");
  EXPECT_TRUE(fs::exists(dir / "hv" / "al_resolution_0.25" / "probes.csv"));
  EXPECT_HAS(r.out, "(not reached)");
  const std::string section = slurp(dir / "hv" / "report.md");
  EXPECT_HAS(section, "## High-velocity impacts");
  EXPECT_HAS(section, "| advance through the plate, 8 us (mm) | - | 20.5 | 21.9 |");
  EXPECT_HAS(section, "not reached (the run ends at 0.04 us)");
  EXPECT_HAS(section, "steel on aluminium: **not run yet**");
  EXPECT_HAS(section, "| resolution (of the paper's) | material particles | pressure at the projectile's "
                      "centre, 1 us (GPa) | lowest pressure in the materials, 2 us (GPa) |");
  // Measured at 1 us, unlike the full run's row: a pressure of the order of the paper's 18.6
  // GPa (at a quarter of its resolution, 411 particles, within 15 %).
  std::smatch row;
  ASSERT_TRUE(std::regex_search(section, row, std::regex(R"(\| 0\.25 \| 411 \| ([0-9.]+) \|)"))) << section;
  EXPECT_NEAR(std::stod(row[1]), 18.6, 0.15 * 18.6);
  EXPECT_HAS(section, "| 1 | 7,014 | - | - |");
  EXPECT_HAS(section, "| paper | 7,005 | 18.6 | -15.9 |");
  EXPECT_HAS(section, "Against the paper: pressure at the projectile's centre, 1 us: ");
  // The volumetric error: over the run from history.csv (the times of 1, 4 and 8 us are not
  // reached).
  EXPECT_HAS(section, "Volumetric error (eq. 46; the paper gives none for this problem");
  EXPECT_HAS(section, "the largest at a free surface over the run is ");
  EXPECT_HAS(section, "](figures/fig12_al_pressure.png)");
  EXPECT_TRUE(is_png(dir / "hv" / "figures" / "fig12_al_pressure.png"));
  EXPECT_TRUE(is_png(dir / "hv" / "figures" / "fig12_al_material.png"));
  for (const char* panel : {"pressure_0.01us.png", "material_0.04us.png"})
    EXPECT_TRUE(is_png(dir / "hv" / "figures" / "al" / panel)) << panel;

  // The document from this section and a missing one.
  const fs::path document = dir / "docs" / "validation.md";
  fs::remove_all(dir / "docs");
  fs::create_directories(dir / "docs");
  const Outcome a = script(dir, kSource + "/validation/report.py " + (dir / "hv" / "report.md").string() +
                                    " " + (dir / "lv_impact" / "report.md").string() + " -o " +
                                    document.string());
  ASSERT_EQ(a.status, 0) << a.out << a.err;
  const std::string text = slurp(document);
  EXPECT_HAS(text, "# Validation: the paper's three problems");
  EXPECT_HAS(text, "make validate");
  EXPECT_HAS(text, "- High-velocity impacts: steel on aluminium");
  EXPECT_HAS(text, "- lv_impact: every case");
  EXPECT_HAS(text, "](validation/hv_fig12_al_pressure.png)");
  EXPECT_TRUE(is_png(dir / "docs" / "validation" / "hv_fig12_al_pressure.png"));
  EXPECT_EQ(text.find("](figures/"), std::string::npos) << "a link left pointing at the runs";
}

// A run that fails (here at its first step: run.dt_min above the stable step) is reported as
// failed, with tessera's message, and the script's status is 3; report.py lists it.
TEST(ValidationReport, AFailedRunIsReportedAsFailed) {
  const fs::path dir = tessera::testing_cli::test_directory();
  fs::remove_all(dir / "hv");
  const Outcome r = script(dir, kSource + "/validation/hv_impact.py --run --case steel --out " +
                                    (dir / "hv").string() + " --tessera " + TESSERA_BINARY +
                                    " --set run.dt_min=1e-6 --times 0.01 --report");
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  const std::string section = slurp(dir / "hv" / "report.md");
  EXPECT_HAS(section, "steel on aluminium (");
  EXPECT_HAS(section, "; **failed**: the simulation went non-physical: step 1");
  // The steel case's figures of section 4.4, the interface's and the focused core's included.
  EXPECT_HAS(section, "| lowest pressure at the steel-aluminium interface, 1 us (GPa) | - | -9.5 | - |");
  EXPECT_HAS(section, "| largest pressure in the projectile, 3-8 us (the focused core) (GPa) | - | 27.2 | - |");
  EXPECT_HAS(section, "aluminium on aluminium: **not run yet**");
  const Outcome a = script(dir, kSource + "/validation/report.py " + (dir / "hv" / "report.md").string() +
                                    " -o " + (dir / "validation.md").string());
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_HAS(slurp(dir / "validation.md"), "**Failed**");
  EXPECT_HAS(slurp(dir / "validation.md"), "- High-velocity impacts: steel on aluminium");
}

}  // namespace
