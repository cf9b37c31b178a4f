// scripts/plot.py: energy and probe histories from the CSV files a run writes, one run or several
// overlaid.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

class PlotScript : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("tessera_plot_" + std::to_string(::getpid()) + "_" + test->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The script runs under the Debian python3 of its first line, which has python3-matplotlib.
  int plot(const std::string& args) const {
    const std::string command = std::string(TESSERA_SOURCE_DIR) + "/scripts/plot.py " + args +
                                " >" + (dir_ / "out").string() + " 2>&1";
    const int raw = std::system(command.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }

  bool is_png(const fs::path& path) const {
    std::ifstream in(path, std::ios::binary);
    std::string signature(8, '\0');
    in.read(signature.data(), 8);
    return in && signature == "\x89PNG\r\n\x1a\n";
  }

  fs::path dir_;
};

constexpr const char* kHistory =
    "step,time,dt,mass,momentum_x,momentum_y,kinetic_energy,internal_energy,total_energy,"
    "plastic_work\n"
    "0,0,0,1,0,0,0,10,10,0\n"
    "1,1e-6,1e-6,1,0,0,4,6,10,0.5\n"
    "2,2e-6,1e-6,1,0,0,5,5,10,1.5\n";

constexpr const char* kProbes =
    "time,probe,x,y,u,pressure\n"
    "0,front,0.1,0.2,0,1e9\n"
    "0,back,0.3,0.2,,2e9\n"
    "1e-6,front,0.1,0.2,5,1.5e9\n"
    "1e-6,back,0.3,0.2,,2.5e9\n";

TEST_F(PlotScript, EnergyHistoryIsAPng) {
  std::ofstream(dir_ / "history.csv") << kHistory;
  const fs::path png = dir_ / "energy.png";
  ASSERT_EQ(plot("energy " + (dir_ / "history.csv").string() + " -o " + png.string()), 0);
  EXPECT_TRUE(is_png(png));
}

TEST_F(PlotScript, ProbeHistoriesArePngs) {
  std::ofstream(dir_ / "probes.csv") << kProbes;
  const std::string probes = (dir_ / "probes.csv").string();
  ASSERT_EQ(plot("probes " + probes + " --field pressure -o " + (dir_ / "p.png").string()), 0);
  EXPECT_TRUE(is_png(dir_ / "p.png"));
  // A field only some probes record, and one chosen probe.
  ASSERT_EQ(plot("probes " + probes + " --field u --probe front -o " + (dir_ / "u.png").string()),
            0);
  EXPECT_TRUE(is_png(dir_ / "u.png"));
}

TEST_F(PlotScript, UnknownFieldProbeOrFileIsStatusTwo) {
  std::ofstream(dir_ / "probes.csv") << kProbes;
  const std::string probes = (dir_ / "probes.csv").string();
  EXPECT_EQ(plot("probes " + probes + " --field sigma -o " + (dir_ / "a.png").string()), 2);
  EXPECT_EQ(plot("probes " + probes + " --field u --probe middle -o " + (dir_ / "b.png").string()),
            2);
  EXPECT_EQ(plot("energy " + (dir_ / "missing.csv").string() + " -o " + (dir_ / "c.png").string()),
            2);
  for (const char* png : {"a.png", "b.png", "c.png"}) EXPECT_FALSE(fs::exists(dir_ / png)) << png;
}

// Several runs in one figure (issue 9: the resolutions of Figs. 7a and 9 overlaid): one file
// per run, labelled, and the per-material history columns chosen with --curve.
TEST_F(PlotScript, SeveralRunsOverlaidInOneFigure) {
  std::ofstream(dir_ / "coarse.csv") << kHistory;
  std::ofstream(dir_ / "fine.csv") << kHistory;
  std::ofstream(dir_ / "p1.csv") << kProbes;
  std::ofstream(dir_ / "p2.csv") << kProbes;
  const std::string histories = (dir_ / "coarse.csv").string() + " " + (dir_ / "fine.csv").string();
  ASSERT_EQ(plot("energy " + histories + " --label 4800 --label 19200 --curve kinetic_energy "
                 "--curve plastic_work -o " + (dir_ / "e.png").string()),
            0);
  EXPECT_TRUE(is_png(dir_ / "e.png"));
  ASSERT_EQ(plot("energy " + histories + " -o " + (dir_ / "d.png").string()), 0);  // default labels
  EXPECT_TRUE(is_png(dir_ / "d.png"));
  ASSERT_EQ(plot("probes " + (dir_ / "p1.csv").string() + " " + (dir_ / "p2.csv").string() +
                 " --field pressure --label a --label b -o " + (dir_ / "p.png").string()),
            0);
  EXPECT_TRUE(is_png(dir_ / "p.png"));
}

TEST_F(PlotScript, OverlayWithTheWrongLabelsOrAMissingCurveIsStatusTwo) {
  std::ofstream(dir_ / "a.csv") << kHistory;
  std::ofstream(dir_ / "b.csv") << kHistory;
  const std::string histories = (dir_ / "a.csv").string() + " " + (dir_ / "b.csv").string();
  EXPECT_EQ(plot("energy " + histories + " --label one -o " + (dir_ / "x.png").string()), 2);
  EXPECT_EQ(plot("energy " + histories + " --curve kinetic_energy_target -o " +
                 (dir_ / "y.png").string()),
            2);
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
  EXPECT_FALSE(fs::exists(dir_ / "y.png"));
}

}  // namespace
