// Pictures: colours, material interfaces and free surfaces, contour lines, `tessera render`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tessera/core/error.hpp"
#include "tessera/io/contour_lines.hpp"
#include "tessera/io/png_render.hpp"
#include "tessera/io/render_snapshot.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

// n_x by n_y unit squares, cell (i, j) = i + n_x j; vertex (i, j) = i + (n_x + 1) j.
CellPolygons unit_squares(int n_x, int n_y) {
  CellPolygons cells;
  for (int j = 0; j <= n_y; ++j)
    for (int i = 0; i <= n_x; ++i) {
      cells.vertex_x.push_back(i);
      cells.vertex_y.push_back(j);
    }
  const auto id = [&](int i, int j) { return i + (n_x + 1) * j; };
  for (int j = 0; j < n_y; ++j)
    for (int i = 0; i < n_x; ++i) {
      for (int v : {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)})
        cells.vertex.push_back(v);
      cells.offset.push_back(static_cast<int>(cells.vertex.size()));
    }
  return cells;
}

struct Rgb {
  int r, g, b;
};

// Reads a PNG back through Cairo.
class Picture {
 public:
  explicit Picture(const fs::path& path)
      : surface_(cairo_image_surface_create_from_png(path.c_str()), cairo_surface_destroy) {}
  bool ok() const { return cairo_surface_status(surface_.get()) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_.get()); }
  int height() const { return cairo_image_surface_get_height(surface_.get()); }
  Rgb at(int x, int y) const {
    const unsigned char* row =
        cairo_image_surface_get_data(surface_.get()) + y * cairo_image_surface_get_stride(surface_.get());
    const std::uint32_t pixel = reinterpret_cast<const std::uint32_t*>(row)[x];
    return {static_cast<int>(pixel >> 16 & 0xff), static_cast<int>(pixel >> 8 & 0xff),
            static_cast<int>(pixel & 0xff)};
  }

 private:
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_;
};

::testing::AssertionResult near(Rgb actual, Rgb expected, int tolerance = 2) {
  if (std::abs(actual.r - expected.r) <= tolerance && std::abs(actual.g - expected.g) <= tolerance &&
      std::abs(actual.b - expected.b) <= tolerance)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "(" << actual.r << ", " << actual.g << ", " << actual.b << ") is not ("
         << expected.r << ", " << expected.g << ", " << expected.b << ")";
}

constexpr Rgb kViridisLow = {68, 1, 84}, kViridisHigh = {253, 231, 37}, kBlack = {0, 0, 0},
              kVoidGrey = {217, 217, 217};
// The map of a 400-pixel-wide picture starts at (16, 44): margin and title band.
constexpr int kLeft = 16, kTop = 44;

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("tessera_render_" + std::to_string(::getpid()) + "_" + test->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Two materials side by side on [0, 2] x [0, 1], density 1 on the left and 2 on the right.
TEST_F(RenderTest, TwoMaterialsShowTheColourMapEndsAndABlackInterface) {
  const CellPolygons cells = unit_squares(2, 1);
  const std::vector<double> density = {1.0, 2.0};
  const std::vector<int> material = {0, 1};
  RenderOptions options;
  options.title = "density";
  options.unit = "kg/m^3";
  options.map_width_pixels = 400;
  options.cell_material = material;
  const Domain domain{0.0, 2.0, 0.0, 1.0};
  const fs::path path = dir_ / "two_materials.png";
  render_cell_field_png(path, cells, domain, density, options);

  const Picture picture(path);
  ASSERT_TRUE(picture.ok());
  const ImageSize size = rendered_image_size(domain, options);
  EXPECT_EQ(picture.width(), size.width);
  EXPECT_EQ(picture.height(), size.height);
  for (int y : {kTop + 20, kTop + 100, kTop + 180}) {
    EXPECT_TRUE(near(picture.at(kLeft + 50, y), kViridisLow)) << y;
    EXPECT_TRUE(near(picture.at(kLeft + 190, y), kViridisLow)) << y;
    EXPECT_TRUE(near(picture.at(kLeft + 210, y), kViridisHigh)) << y;
    EXPECT_TRUE(near(picture.at(kLeft + 350, y), kViridisHigh)) << y;
    // The interface x = 1 is the pixel boundary kLeft + 200; the heavy line covers both sides.
    EXPECT_TRUE(near(picture.at(kLeft + 199, y), kBlack)) << y;
    EXPECT_TRUE(near(picture.at(kLeft + 200, y), kBlack)) << y;
  }
}

// A given colour range is the same for every picture of a series: values at its ends take the
// map's ends, values beyond them too; a reversed range is an error naming the file.
TEST_F(RenderTest, AGivenColourRangeSetsTheBarsEnds) {
  const CellPolygons cells = unit_squares(2, 1);
  const std::vector<double> density = {1.5, 9.0};  // inside the range, and beyond its high end
  RenderOptions options;
  options.map_width_pixels = 400;
  options.range_low = 1.5;
  options.range_high = 3.0;
  const Domain domain{0.0, 2.0, 0.0, 1.0};
  const fs::path path = dir_ / "range.png";
  render_cell_field_png(path, cells, domain, density, options);
  const Picture picture(path);
  ASSERT_TRUE(picture.ok());
  EXPECT_TRUE(near(picture.at(kLeft + 50, kTop + 100), kViridisLow));
  EXPECT_TRUE(near(picture.at(kLeft + 350, kTop + 100), kViridisHigh));

  const std::vector<double> inside = {2.25, 2.25};  // the middle of the range: not an end colour
  render_cell_field_png(path, cells, domain, inside, options);
  const Rgb middle = Picture(path).at(kLeft + 50, kTop + 100);
  EXPECT_FALSE(near(middle, kViridisLow, 40));
  EXPECT_FALSE(near(middle, kViridisHigh, 40));

  options.range_low = 3.0;
  options.range_high = 1.5;
  EXPECT_THROW(render_cell_field_png(dir_ / "reversed.png", cells, domain, density, options),
               InputError);
  EXPECT_FALSE(fs::exists(dir_ / "reversed.png"));
}

TEST_F(RenderTest, OneMaterialHasNoInterfaceLine) {
  const CellPolygons cells = unit_squares(2, 1);
  const std::vector<double> density = {1.0, 2.0};
  const std::vector<int> material = {0, 0};
  RenderOptions options;
  options.map_width_pixels = 400;
  options.cell_material = material;
  const fs::path path = dir_ / "one_material.png";
  render_cell_field_png(path, cells, Domain{0.0, 2.0, 0.0, 1.0}, density, options);
  const Picture picture(path);
  EXPECT_TRUE(near(picture.at(kLeft + 197, kTop + 100), kViridisLow));
  EXPECT_TRUE(near(picture.at(kLeft + 202, kTop + 100), kViridisHigh));
  for (int x : {kLeft + 199, kLeft + 200}) {  // shared by the two colours, not black
    const Rgb edge = picture.at(x, kTop + 100);
    EXPECT_GT(edge.r + edge.g + edge.b, 150) << x;
  }
}

TEST_F(RenderTest, FreeSurfaceAgainstVoidIsABlackLine) {
  const CellPolygons cells = unit_squares(2, 1);
  const std::vector<double> pressure = {5.0, 0.0};
  const std::vector<int> material = {0, 0};
  const std::vector<std::uint8_t> is_void = {0, 1};
  RenderOptions options;
  options.map_width_pixels = 400;
  options.cell_material = material;
  options.blank_cells = is_void;
  const fs::path path = dir_ / "free_surface.png";
  render_cell_field_png(path, cells, Domain{0.0, 2.0, 0.0, 1.0}, pressure, options);
  const Picture picture(path);
  EXPECT_TRUE(near(picture.at(kLeft + 199, kTop + 100), kBlack));
  EXPECT_TRUE(near(picture.at(kLeft + 300, kTop + 100), kVoidGrey));
}

TEST_F(RenderTest, MeshLinesAreDrawnOnEveryEdge) {
  const CellPolygons cells = unit_squares(4, 2);
  const std::vector<double> value(8, 1.0);
  RenderOptions options;
  options.map_width_pixels = 400;
  options.draw_mesh = true;
  const fs::path path = dir_ / "mesh.png";
  render_cell_field_png(path, cells, Domain{0.0, 4.0, 0.0, 2.0}, value, options);
  const Picture picture(path);
  const Rgb inside = picture.at(kLeft + 50, kTop + 50);
  const Rgb on_edge = picture.at(kLeft + 100, kTop + 50);  // the edge x = 1
  EXPECT_LT(on_edge.r + on_edge.g + on_edge.b, inside.r + inside.g + inside.b - 30);
}

// Mesh lines fade where cells are small on the picture: 200 x 100 cells on a 400-pixel map are
// 2 pixels across, and --mesh leaves the map the cells' colour instead of painting it dark.
TEST_F(RenderTest, MeshLinesFadeWhereCellsAreAFewPixelsAcross) {
  const CellPolygons cells = unit_squares(200, 100);
  const std::vector<double> value(200 * 100, 1.0);
  RenderOptions options;
  options.map_width_pixels = 400;
  const fs::path plain = dir_ / "plain.png", meshed = dir_ / "meshed.png";
  render_cell_field_png(plain, cells, Domain{0.0, 200.0, 0.0, 100.0}, value, options);
  options.draw_mesh = true;
  render_cell_field_png(meshed, cells, Domain{0.0, 200.0, 0.0, 100.0}, value, options);
  const Picture a(plain), b(meshed);
  for (int x : {51, 100, 151, 200})
    EXPECT_TRUE(near(b.at(kLeft + x, kTop + 51), a.at(kLeft + x, kTop + 51), 3)) << x;
}

// A linear field is reproduced exactly by the linear interpolant on the Delaunay triangles, so
// every contour segment lies on its level line, also across the 4-cell (co-circular) vertices.
TEST(ContourLines, LinearFieldGivesSegmentsOnTheLevelLines) {
  const CellPolygons cells = unit_squares(5, 4);
  std::vector<double> value;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i) value.push_back(0.5 * ((i + 0.5) + 2.0 * (j + 0.5)));
  const auto segments = contour_segments(cells, value, 0.5);
  ASSERT_FALSE(segments.empty());
  double length = 0.0;
  for (const Segment& s : segments) {
    const double level0 = 0.5 * (s.x0 + 2.0 * s.y0), level1 = 0.5 * (s.x1 + 2.0 * s.y1);
    EXPECT_NEAR(level0, level1, 1e-12);
    EXPECT_NEAR(std::remainder(level0, 0.5), 0.0, 1e-12);
    length += std::hypot(s.x1 - s.x0, s.y1 - s.y0);
  }
  // The values run from 0.75 to 5.75 over the centroids' hull [0.5, 4.5] x [0.5, 3.5]; level
  // line x + 2 y = 2 level has length sqrt(5)/2 times its extent in x inside the hull.
  double expected = 0.0;
  for (double level = 1.0; level <= 5.5 + 1e-12; level += 0.5) {
    const double x_lo = std::max(0.5, 2 * level - 7.0), x_hi = std::min(4.5, 2 * level - 1.0);
    if (x_hi > x_lo) expected += std::sqrt(5.0) * (x_hi - x_lo) / 2.0;
  }
  EXPECT_NEAR(length, expected, 1e-9);
}

// Round-off about a level is no structure: a region at rest whose values are 1e-13 of noise
// about zero (the undisturbed target ahead of a wave) draws no line, while the field's real
// levels beside it are drawn as before.
TEST(ContourLines, RoundOffAboutALevelDrawsNoLine) {
  const int nx = 10, ny = 4;
  const CellPolygons cells = unit_squares(nx, ny);
  std::vector<double> value;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      value.push_back(i < 5 ? 5.0 - i : ((i + j) % 2 ? 1e-13 : -1e-13));  // 5 ... 1, then noise
  const auto segments = contour_segments(cells, value, 0.5);
  ASSERT_FALSE(segments.empty());
  for (const Segment& s : segments) EXPECT_LT(std::max(s.x0, s.x1), 5.5 + 1e-12);  // none in the noise
  // Between the last real value (1 at x = 4.5) and the region at zero (x = 5.5) the level 0.5
  // is drawn across the channel; nothing beyond (the region is all on level 0).
  double reach = 0.0;
  for (const Segment& s : segments) reach = std::max(reach, std::max(s.x0, s.x1));
  EXPECT_GT(reach, 4.9);
}

TEST(ContourLines, VoidCellsTakePartInNoTriangle) {
  const CellPolygons cells = unit_squares(2, 2);
  const double nan = std::nan("");
  EXPECT_TRUE(contour_segments(cells, std::vector<double>{0.0, 1.0, nan, 1.0}, 0.5).empty());
}

TEST(ContourLines, TooManyLevelsIsAnError) {
  const CellPolygons cells = unit_squares(2, 1);
  EXPECT_THROW(contour_segments(cells, std::vector<double>{0.0, 1.0}, 1e-6), std::runtime_error);
}

// ---- `tessera render` --------------------------------------------------------------------

struct Result {
  int status;
  std::string err;
};

Result tessera(const std::string& args, const fs::path& dir) {
  const std::string command = std::string(TESSERA_BINARY) + " " + args + " >/dev/null 2>" +
                              (dir / "err").string();
  const int raw = std::system(command.c_str());
  std::ifstream in(dir / "err");
  std::stringstream err;
  err << in.rdbuf();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, err.str()};
}

TEST_F(RenderTest, RenderCommandDrawsASnapshotField) {
  const std::string sod = std::string(TESSERA_SOURCE_DIR) + "/examples/sod.toml";
  ASSERT_EQ(tessera("run " + sod + " -o " + (dir_ / "sod").string() +
                        " --set run.end_time=0.05 --set output.history_interval=0.01",
                    dir_).status,
            0);
  const fs::path snapshot = dir_ / "sod/snapshot_00001.h5";
  const fs::path png = dir_ / "pressure.png";
  const Result r = tessera("render " + snapshot.string() + " --field pressure -o " +
                               png.string() + " --contours 0.05 --width 600",
                           dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const Picture picture(png);
  ASSERT_TRUE(picture.ok());
  RenderOptions options;
  options.map_width_pixels = 600;
  EXPECT_EQ(picture.width(), rendered_image_size(Domain{0.0, 1.0, 0.0, 0.05}, options).width);
  EXPECT_TRUE(near(picture.at(kLeft + 10, kTop + 10), kViridisHigh, 40));  // p = 1 on the left
  EXPECT_EQ(tessera("render " + snapshot.string() + " --field density --mesh --log -o " +
                        (dir_ / "density.png").string(),
                    dir_).status,
            0);
  EXPECT_TRUE(Picture(dir_ / "density.png").ok());
  // A window: the picture's map is the window's shape, its colour bar the window's own range
  // (here all high-pressure gas: the top colour across).
  ASSERT_EQ(tessera("render " + snapshot.string() + " --field pressure --width 600 --window 0,0.1,0,0.05 -o " +
                        (dir_ / "window.png").string(),
                    dir_).status,
            0);
  const Picture zoom(dir_ / "window.png");
  ASSERT_TRUE(zoom.ok());
  EXPECT_EQ(zoom.height(), rendered_image_size(Domain{0.0, 0.1, 0.0, 0.05}, options).height);
  const Result backwards = tessera("render " + snapshot.string() + " --field pressure --window 1,0,0,1 -o " +
                                       (dir_ / "no.png").string(),
                                   dir_);
  EXPECT_EQ(backwards.status, 2);
  EXPECT_NE(backwards.err.find("needs x0 < x1"), std::string::npos) << backwards.err;
  // The volumetric error of eq. (46) is the snapshot's, not a particle field: the undisturbed
  // gas at the left end has none, the middle of a -1 to 1 % bar, not its low end.
  ASSERT_EQ(tessera("render " + snapshot.string() + " --field volume_error --range -1 1 --width 600 -o " +
                        (dir_ / "volume_error.png").string(),
                    dir_).status,
            0);
  const Picture volume_error(dir_ / "volume_error.png");
  ASSERT_TRUE(volume_error.ok());
  EXPECT_FALSE(near(volume_error.at(kLeft + 10, kTop + 10), kViridisLow, 40));
  EXPECT_FALSE(near(volume_error.at(kLeft + 10, kTop + 10), kViridisHigh, 40));
  // --range: p = 1 on the left is the middle of 0 to 2, not the top of the bar.
  ASSERT_EQ(tessera("render " + snapshot.string() + " --field pressure --range 0 2 --width 600 -o " +
                        png.string(),
                    dir_).status,
            0);
  EXPECT_FALSE(near(Picture(png).at(kLeft + 10, kTop + 10), kViridisHigh, 40));
  EXPECT_EQ(tessera("render " + snapshot.string() + " --field pressure --range 2 0 -o " +
                        (dir_ / "reversed.png").string(),
                    dir_).status,
            2);

  const Result unknown = tessera("render " + snapshot.string() + " --field sigma -o " +
                                     (dir_ / "x.png").string(),
                                 dir_);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("sigma"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("von_mises"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("temperature"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("yield_ratio"), std::string::npos) << unknown.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
  // The snapshot's yield ratio is a field too; a gas has none to draw, and says so.
  const Result no_strength = tessera("render " + snapshot.string() + " --field yield_ratio -o " +
                                         (dir_ / "yield.png").string(),
                                     dir_);
  EXPECT_EQ(no_strength.status, 2);
  EXPECT_NE(no_strength.err.find("no finite value"), std::string::npos)
      << no_strength.err;
  EXPECT_EQ(tessera("render /nonexistent.h5 --field density -o " + (dir_ / "y.png").string(),
                    dir_).status,
            2);

  // A run's directory: --time takes the snapshot nearest it (0 and 0.05 s here); without it
  // every snapshot becomes a frame, all on one colour bar; --time with a file is refused.
  const fs::path run = dir_ / "sod";
  EXPECT_EQ(snapshot_nearest(run, 0.01).filename(), "snapshot_00000.h5");
  EXPECT_EQ(snapshot_nearest(run, 0.04).filename(), "snapshot_00001.h5");
  EXPECT_EQ(tessera("render " + run.string() + " --time 0.04 --field pressure -o " +
                        (dir_ / "nearest.png").string(),
                    dir_).status,
            0);
  EXPECT_TRUE(Picture(dir_ / "nearest.png").ok());
  const Result frames = tessera("render " + run.string() + " --field pressure --width 300 -o " +
                                    (dir_ / "frames").string(),
                                dir_);
  ASSERT_EQ(frames.status, 0) << frames.err;
  ASSERT_TRUE(Picture(dir_ / "frames/pressure_00000.png").ok());
  ASSERT_TRUE(Picture(dir_ / "frames/pressure_00001.png").ok());
  // One bar for the series: the initial p = 1 is its top in the first frame and in the last.
  EXPECT_TRUE(near(Picture(dir_ / "frames/pressure_00000.png").at(kLeft + 5, kTop + 5), kViridisHigh, 40));
  EXPECT_TRUE(near(Picture(dir_ / "frames/pressure_00001.png").at(kLeft + 5, kTop + 5), kViridisHigh, 40));
  const Result file_with_time = tessera("render " + snapshot.string() + " --time 0.04 --field pressure -o " +
                                            (dir_ / "z.png").string(),
                                        dir_);
  EXPECT_EQ(file_with_time.status, 2);
  EXPECT_NE(file_with_time.err.find("give the run's directory"), std::string::npos) << file_with_time.err;
  EXPECT_THROW(snapshot_nearest(dir_ / "frames", 0.0), InputError);  // no snapshots there
}

// --field material: each material in its own colour with a legend of the names (flyer index 0,
// target 1 of 3: the low and the middle of the colour map; the void material's cells are all
// blank, so it is listed once, as "void", in grey) in place of a colour bar of indices.
TEST_F(RenderTest, MaterialFieldHasALegendOfTheMaterialNames) {
  const std::string deck = std::string(TESSERA_SOURCE_DIR) + "/examples/spall_plate.toml";
  ASSERT_EQ(tessera("run " + deck + " -o " + (dir_ / "spall").string() + " --set run.end_time=1e-8",
                    dir_).status,
            0);
  const fs::path png = dir_ / "material.png";
  ASSERT_EQ(tessera("render " + (dir_ / "spall/snapshot_00000.h5").string() +
                        " --field material --width 600 -o " + png.string(),
                    dir_).status,
            0);
  const Picture picture(png);
  ASSERT_TRUE(picture.ok());
  const int swatch_x = kLeft + 600 + 24 + 7;  // the legend's swatches, 20 px apart
  EXPECT_TRUE(near(picture.at(swatch_x, kTop + 7), kViridisLow, 10));        // flyer
  EXPECT_TRUE(near(picture.at(swatch_x, kTop + 27), Rgb{33, 145, 140}, 10));  // target
  EXPECT_TRUE(near(picture.at(swatch_x, kTop + 47), kVoidGrey, 10));  // void
  EXPECT_TRUE(near(picture.at(swatch_x, kTop + 67), Rgb{255, 255, 255}, 10));  // nothing more
}

}  // namespace
}  // namespace tessera
