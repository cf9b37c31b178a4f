// The paper's second problem (section 4.3): examples/lv_impact.toml and
// validation/lv_impact.py. The deck makes Table VI's particle counts (void included) at each of
// its five resolutions; the script runs the coarsest (4,800 particles, a few seconds), prints it
// beside the paper, draws Figs. 7a, 8 and 9 and writes its section of docs/validation.md. The
// full five (validation/lv_impact.py --run, make validate) are not for CI.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../unit/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kDeck = std::string(TESSERA_SOURCE_DIR) + "/examples/lv_impact.toml";

struct Resolution {
  int particles;
  double spacing;  // 30 mm over the grid's x count
  int n_recon;
};

// Table VI.
const std::vector<Resolution> kTableVI = {{4800, 0.0005, 1},     {19200, 0.00025, 3},
                                          {30000, 0.0002, 5},    {76800, 0.000125, 8},
                                          {120000, 0.0001, 10}};

TEST(LowVelocityImpact, DeckMakesTableVIsParticleCounts) {
  for (const Resolution& r : kTableVI) {
    std::ostringstream sets;
    for (int region = 0; region < 3; ++region)
      sets << " --set region[" << region << "].spacing=" << r.spacing;
    sets << " --set run.mesh_rebuild_every=" << r.n_recon;
    const auto result = tessera::testing_cli::run_tessera("check " + kDeck + sets.str());
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_NE(result.out.find("valid, " + std::to_string(r.particles) + " particles"),
              std::string::npos)
        << result.out;
  }
}

bool is_png(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string signature(8, '\0');
  in.read(signature.data(), 8);
  return in && signature == "\x89PNG\r\n\x1a\n";
}

// The last row's total energy against the projectile's initial kinetic energy (section 4.3.2).
double energy_error(const fs::path& history) {
  std::ifstream in(history);
  std::string line, last, first;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  std::getline(in, first);
  last = first;
  while (std::getline(in, line)) last = line;
  auto cell = [&](const std::string& row, const std::string& column) {
    std::stringstream cells(row);
    std::string value;
    for (const std::string& name : header) {
      std::getline(cells, value, ',');
      if (name == column) return std::stod(value);
    }
    ADD_FAILURE() << "no column " << column;
    return std::nan("");
  };
  const double initial = cell(first, "kinetic_energy_projectile");
  return std::abs(cell(last, "total_energy") - initial) / initial;
}

TEST(LowVelocityImpact, ValidationScriptRunsTheCoarsestResolution) {
  const fs::path dir = tessera::testing_cli::test_directory();
  fs::remove_all(dir / "runs");
  const std::string command = std::string(TESSERA_SOURCE_DIR) +
                              "/validation/lv_impact.py --run --quick --report --out " +
                              (dir / "runs").string() + " --tessera " + TESSERA_BINARY + " >" +
                              (dir / "stdout").string() + " 2>" + (dir / "stderr").string();
  const int raw = std::system(command.c_str());
  const std::string out = tessera::testing_cli::slurp(dir / "stdout");
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0)
      << out << tessera::testing_cli::slurp(dir / "stderr");
  for (const char* expected : {"4800", "energy error at 3 us: paper 0.0052 %", "near 1.35 us",
                               "sigma_x in the materials at 2 us"})
    EXPECT_NE(out.find(expected), std::string::npos) << expected << "\n" << out;
  // Energy is conserved to round-off (the paper: 0.0052 %).
  EXPECT_LT(energy_error(dir / "runs" / "4800" / "history.csv"), 1e-10);
  for (const char* figure :
       {"fig7a_energies.png", "fig8_stress_xx_2us.png", "fig8_stress_xx_3us.png",
        "fig8_pressure_2us.png", "fig8_pressure_3us.png", "fig9_u.png", "fig9_pressure.png",
        "fig9_density.png", "fig9_stress_xx.png"})
    EXPECT_TRUE(is_png(dir / "runs" / "figures" / figure)) << figure;
  // --report: the markdown section for docs/validation.md, the other four resolutions not run.
  const std::string section = tessera::testing_cli::slurp(dir / "runs" / "report.md");
  for (const char* expected :
       {"## Low-velocity impact", "| 4800 | 60 x 80 | 1 |", "19200 particles: **not run yet**",
        "120000 particles: **not run yet**", "wall time", "](figures/fig7a_energies.png)",
        "One resolution only: no convergence figure"})
    EXPECT_NE(section.find(expected), std::string::npos) << expected << "\n" << section;
  fs::remove_all(dir / "runs");
}

TEST(LowVelocityImpact, ValidationScriptWithoutRunsSaysSo) {
  const fs::path dir = tessera::testing_cli::test_directory();
  const std::string command = std::string(TESSERA_SOURCE_DIR) +
                              "/validation/lv_impact.py --quick --out " +
                              (dir / "nothing").string() + " >" + (dir / "stdout").string() +
                              " 2>" + (dir / "stderr").string();
  const int raw = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 2);
  const std::string err = tessera::testing_cli::slurp(dir / "stderr");
  EXPECT_NE(err.find("run with --run first"), std::string::npos) << err;
}

}  // namespace
