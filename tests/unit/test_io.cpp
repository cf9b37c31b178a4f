// Outputs: history.csv, HDF5 snapshots and their XDMF index, CSV export, PNG pictures.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <unistd.h>

#include "tessera/core/error.hpp"
#include "tessera/diagnostics/volume_error.hpp"
#include "tessera/io/csv_export.hpp"
#include "tessera/io/history.hpp"
#include "tessera/io/png_render.hpp"
#include "tessera/io/snapshot.hpp"
#include "tessera/strength/strength_model.hpp"

// Fontconfig (under Cairo's text) keeps caches it never frees; LeakSanitizer, in the sanitizer
// build, would otherwise report them when the test binary exits.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }

namespace tessera {
namespace {

namespace fs = std::filesystem;

// The box [0,2] x [0,1] split into two unit squares:
//
//   3 ---- 4 ---- 5
//   |  c0  |  c1  |
//   0 ---- 1 ---- 2
//
// Face 0 is the interior face (c0 | c1); the others are wall faces to mirror ghosts 2..7.
Mesh two_square_mesh() {
  Mesh m;
  m.n_cells = 2;
  m.ghost_source = {0, 0, 0, 1, 1, 1};
  m.ghost_mirror_x = {1, 0, 0, 1, 0, 0};
  m.ghost_mirror_y = {0, 1, 1, 0, 1, 1};
  m.ghost_shift_x = {0.0, 0.0, 0.0, 4.0, 0.0, 0.0};
  m.ghost_shift_y = {0.0, 0.0, 2.0, 0.0, 0.0, 2.0};
  m.ghost_flip_u = m.ghost_mirror_x;
  m.ghost_flip_v = m.ghost_mirror_y;
  m.ghost_boundary.assign(6, static_cast<std::uint8_t>(BoundaryKind::wall));
  m.ghost_side = {static_cast<std::uint8_t>(Side::x_min), static_cast<std::uint8_t>(Side::y_min),
                  static_cast<std::uint8_t>(Side::y_max), static_cast<std::uint8_t>(Side::x_max),
                  static_cast<std::uint8_t>(Side::y_min), static_cast<std::uint8_t>(Side::y_max)};
  m.cell_area = {1.0, 1.0};
  m.vertex_x = {0, 1, 2, 0, 1, 2};
  m.vertex_y = {0, 0, 0, 1, 1, 1};
  //                 int  c0:bot c0:top c0:left c1:bot c1:right c1:top
  m.face_left = {0, 0, 0, 0, 1, 1, 1};
  m.face_right = {1, 3, 4, 2, 6, 5, 7};
  m.face_vertex_a = {1, 0, 4, 3, 1, 2, 5};
  m.face_vertex_b = {4, 1, 3, 0, 2, 5, 4};
  for (std::size_t f = 0; f < m.face_left.size(); ++f) {
    const int a = m.face_vertex_a[f], b = m.face_vertex_b[f];
    const double dx = m.vertex_x[b] - m.vertex_x[a], dy = m.vertex_y[b] - m.vertex_y[a];
    m.face_length.push_back(1.0);
    m.face_normal_x.push_back(dy);
    m.face_normal_y.push_back(-dx);
    m.face_mid_x.push_back(0.5 * (m.vertex_x[a] + m.vertex_x[b]));
    m.face_mid_y.push_back(0.5 * (m.vertex_y[a] + m.vertex_y[b]));
  }
  m.cell_face_offset = {0, 4, 8};
  m.cell_faces = {1, 0, 2, 3, 4, 5, 6, 0};  // counter-clockwise from the bottom face
  return m;
}

Domain two_square_domain() { return Domain{0.0, 2.0, 0.0, 1.0}; }

// Values that print with many digits, so a lossy round trip would show.
Particles two_particles() {
  Particles p;
  p.add(0.5, 0.5, 0.1, -1.0 / 3.0, 2.0, 2.5, 1.0 / 7.0, 0, false);
  p.add(1.5 + 1e-13, 0.5, -2.5e-7, 1e300, 0.9, 1.0, 3.0e5, 1, true);
  p.pressure = {101325.0 / 3.0, 0.0};
  p.sound_speed = {340.29, 1.0e-9};
  p.deviatoric_xx = {1.5e8, -0.0};
  p.deviatoric_yy = {-7.5e7, 2.0};
  p.deviatoric_xy = {1.0 / 9.0, 3.0};
  p.plastic_strain = {0.0125, 0.0};
  return p;
}

MaterialTable two_materials() {
  MaterialTable materials(2);
  materials[0].name = "copper";
  materials[1].name = "void";
  return materials;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, separator);) parts.push_back(part);
  return parts;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

// Every element is closed, in order (enough XML to catch a broken writer).
bool tags_balance(const std::string& xml) {
  std::vector<std::string> open;
  for (auto at = xml.find('<'); at != std::string::npos; at = xml.find('<', at + 1)) {
    const auto end = xml.find('>', at);
    if (end == std::string::npos) return false;
    const std::string tag = xml.substr(at + 1, end - at - 1);
    if (tag.starts_with('?') || tag.starts_with('!') || tag.ends_with('/')) continue;
    if (tag.starts_with('/')) {
      if (open.empty() || open.back() != tag.substr(1)) return false;
      open.pop_back();
    } else {
      open.push_back(tag.substr(0, tag.find(' ')));
    }
  }
  return open.empty();
}

std::vector<int> read_int_dataset(const fs::path& file, const char* name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(f, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<int> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(set, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(f);
  return values;
}

std::vector<double> read_double_dataset(const fs::path& file, const char* name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(f, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(f);
  return values;
}

class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("tessera_io_" + std::to_string(::getpid()) + "_" + test->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    for (const auto& entry : fs::directory_iterator(dir_))
      EXPECT_NE(entry.path().extension(), ".tmp") << "temporary file left: " << entry.path();
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(IoTest, HistoryHasHeaderAndFullPrecisionRows) {
  const fs::path path = dir_ / "history.csv";
  const Totals totals{2.9, 0.1 / 3.0, -1e-300, 1.0 / 7.0, 123456.789012345678, 0.0};
  {
    HistoryWriter history(path, {"probe_pressure"});
    history.write({.step = 7, .time = 0.2, .dt = 1e-6 / 3.0, .totals = totals,
                   .extra = {{"probe_pressure", 101325.0 / 3.0}}});
    // Flushed per row: readable while the writer is still open.
    EXPECT_EQ(split(read_text(path), '\n').size(), 2u);
  }
  const auto lines = split(read_text(path), '\n');
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0],
            "step,time,dt,mass,momentum_x,momentum_y,kinetic_energy,internal_energy,"
            "total_energy,probe_pressure");
  const auto cells = split(lines[1], ',');
  ASSERT_EQ(cells.size(), 10u);
  EXPECT_EQ(cells[0], "7");
  const double expected[] = {0.2,
                             1e-6 / 3.0,
                             totals.mass,
                             totals.momentum_x,
                             totals.momentum_y,
                             totals.kinetic_energy,
                             totals.internal_energy,
                             totals.total_energy,
                             101325.0 / 3.0};
  for (std::size_t i = 0; i < std::size(expected); ++i)
    EXPECT_EQ(std::strtod(cells[i + 1].c_str(), nullptr), expected[i]) << lines[0];
}

TEST_F(IoTest, HistoryInUnwritableDirectoryIsInputError) {
  EXPECT_THROW(HistoryWriter(dir_ / "missing" / "history.csv"), InputError);
}

TEST_F(IoTest, VolumeErrorIsEquation46) {
  const auto errors = volume_errors(two_square_mesh(), PlanarCoordinates(), two_particles());
  // Cell 0: V_geom = 1, m/rho = 2/2.5 = 0.8; cell 1: V_geom = 1, m/rho = 0.9.
  EXPECT_DOUBLE_EQ(errors[0], (1.0 - 0.8) / 0.8);
  EXPECT_DOUBLE_EQ(errors[1], (1.0 - 0.9) / 0.9);
}

TEST_F(IoTest, SnapshotRoundTripsEveryField) {
  const Particles p = two_particles();
  const Mesh mesh = two_square_mesh();
  const fs::path path = dir_ / "snapshot_000042.h5";
  const SnapshotInfo info = write_snapshot(path, p, mesh, PlanarCoordinates(), two_materials(), 0.2 / 3.0, 42);
  EXPECT_EQ(info.file, path);
  EXPECT_EQ(info.n_cells, 2u);
  EXPECT_EQ(info.n_vertices, 6u);
  EXPECT_EQ(info.topology_length, 12u);

  const SnapshotData data = read_snapshot(path);
  EXPECT_EQ(data.time, 0.2 / 3.0);
  EXPECT_EQ(data.step, 42);
  const Particles& q = data.particles;
  EXPECT_EQ(q.x, p.x);
  EXPECT_EQ(q.y, p.y);
  EXPECT_EQ(q.u, p.u);
  EXPECT_EQ(q.v, p.v);
  EXPECT_EQ(q.mass, p.mass);
  EXPECT_EQ(q.density, p.density);
  EXPECT_EQ(q.internal_energy, p.internal_energy);
  EXPECT_EQ(q.pressure, p.pressure);
  EXPECT_EQ(q.sound_speed, p.sound_speed);
  EXPECT_EQ(q.deviatoric_xx, p.deviatoric_xx);
  EXPECT_EQ(q.deviatoric_yy, p.deviatoric_yy);
  EXPECT_EQ(q.deviatoric_xy, p.deviatoric_xy);
  EXPECT_EQ(q.plastic_strain, p.plastic_strain);
  EXPECT_EQ(q.material, p.material);
  EXPECT_EQ(q.is_void, p.is_void);
  EXPECT_EQ(data.volume_error, volume_errors(mesh, PlanarCoordinates(), p));
  EXPECT_EQ(data.material_names, (std::vector<std::string>{"copper", "void"}));
}

TEST_F(IoTest, SnapshotHoldsPolygonMeshAndVelocityVectorsForParaView) {
  const fs::path path = dir_ / "snapshot.h5";
  write_snapshot(path, two_particles(), two_square_mesh(), PlanarCoordinates(), two_materials(), 0.0, 0);
  // Per cell: polygon type 3, four vertices, ids counter-clockwise.
  EXPECT_EQ(read_int_dataset(path, "/mesh/topology"),
            (std::vector<int>{3, 4, 0, 1, 4, 3, 3, 4, 1, 2, 5, 4}));
  EXPECT_EQ(read_double_dataset(path, "/mesh/vertices"),
            (std::vector<double>{0, 0, 1, 0, 2, 0, 0, 1, 1, 1, 2, 1}));
  const Particles p = two_particles();
  EXPECT_EQ(read_double_dataset(path, "/fields/velocity"),
            (std::vector<double>{p.u[0], p.v[0], 0.0, p.u[1], p.v[1], 0.0}));
}

TEST_F(IoTest, SnapshotIndexIsWellFormedXdmf) {
  const Particles p = two_particles();
  const Mesh mesh = two_square_mesh();
  SnapshotSeries series(dir_ / "snapshots.xdmf");
  series.add(write_snapshot(dir_ / "snapshot_0.h5", p, mesh, PlanarCoordinates(), two_materials(), 0.0, 0));
  series.add(write_snapshot(dir_ / "snapshot_1.h5", p, mesh, PlanarCoordinates(), two_materials(), 0.25, 10));

  const std::string xml = read_text(dir_ / "snapshots.xdmf");
  EXPECT_TRUE(xml.starts_with("<?xml"));
  EXPECT_TRUE(tags_balance(xml)) << xml;
  EXPECT_EQ(count_of(xml, "CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(count_of(xml, "GridType=\"Uniform\""), 2u);
  EXPECT_EQ(count_of(xml, "<Time Value=\"0\"/>"), 1u);
  EXPECT_EQ(count_of(xml, "<Time Value=\"0.25\"/>"), 1u);
  EXPECT_EQ(count_of(xml, "TopologyType=\"Mixed\" NumberOfElements=\"2\""), 2u);
  EXPECT_EQ(count_of(xml, "Dimensions=\"12\""), 2u);  // sum over cells of 2 + 4
  EXPECT_EQ(count_of(xml, "GeometryType=\"XY\""), 2u);
  EXPECT_EQ(count_of(xml, "Dimensions=\"6 2\""), 2u);
  for (const char* name : {"density", "pressure", "internal_energy", "material", "volume_error", "power_weight"})
    EXPECT_EQ(count_of(xml, fmt::format("<Attribute Name=\"{}\" AttributeType=\"Scalar\" "
                                        "Center=\"Cell\">", name)),
              2u)
        << name;
  EXPECT_EQ(count_of(xml, "AttributeType=\"Vector\""), 2u);
  EXPECT_EQ(count_of(xml, "Dimensions=\"2 3\""), 2u);

  // Every heavy-data reference names an existing file, relative to the index.
  const std::string opening = "Format=\"HDF\">";
  std::size_t references = 0;
  for (auto at = xml.find(opening); at != std::string::npos; at = xml.find(opening, at + 1)) {
    const auto begin = at + opening.size();
    const auto [file, dataset] = [&] {
      const std::string item = xml.substr(begin, xml.find("</DataItem>", begin) - begin);
      return std::pair(item.substr(0, item.find(':')), item.substr(item.find(':') + 1));
    }();
    EXPECT_TRUE(fs::exists(dir_ / file)) << file;
    EXPECT_TRUE(dataset.starts_with('/')) << dataset;
    ++references;
  }
  EXPECT_EQ(references, 2u * 22u);  // topology, geometry, 19 scalars, velocity
}

// The CSV names the deviator as snapshots and probes do, and gives the yield ratio: 1 for a
// deviator on the paper's yield surface (eq. 16), s = (s, s, 0) with 2 s^2 = (2/3) Y^2, NaN in
// the void; von_mises, which counts s_zz = -2 s, reads sqrt(3) Y there.
TEST_F(IoTest, CsvNamesTheDeviatorAsSnapshotsDoAndGivesTheYieldRatio) {
  constexpr double kYield = 3.0e8;
  MaterialTable materials = two_materials();
  materials[0].strength = std::make_shared<ElasticPerfectlyPlastic>(2.76e10, kYield);
  Particles p = two_particles();
  p.deviatoric_xx[0] = kYield / std::sqrt(3.0);
  p.deviatoric_yy[0] = kYield / std::sqrt(3.0);
  p.deviatoric_xy[0] = 0.0;
  const fs::path snapshot = dir_ / "yielding.h5";
  write_snapshot(snapshot, p, two_square_mesh(), PlanarCoordinates(), materials, 0.1, 3);
  const fs::path path = dir_ / "yielding.csv";
  export_particles_csv(read_snapshot(snapshot), path);
  const auto lines = split(read_text(path), '\n');
  const auto header = split(lines[0], ',');
  EXPECT_EQ(std::count(header.begin(), header.end(), "s_xx"), 0);
  auto value = [&](std::size_t row, const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return std::strtod(split(lines[row], ',')[static_cast<std::size_t>(at - header.begin())].c_str(), nullptr);
  };
  EXPECT_EQ(value(1, "deviatoric_xx"), p.deviatoric_xx[0]);
  EXPECT_NEAR(value(1, "yield_ratio"), 1.0, 1e-12);
  EXPECT_NEAR(value(1, "von_mises"), std::sqrt(3.0) * kYield, 1e-6 * kYield);
  EXPECT_TRUE(std::isnan(value(2, "yield_ratio")));
  EXPECT_TRUE(std::isnan(value(1, "temperature")));  // no specific heat
}

TEST_F(IoTest, CsvExportHasHeaderAndOneRowPerParticle) {
  const fs::path snapshot = dir_ / "snapshot.h5";
  write_snapshot(snapshot, two_particles(), two_square_mesh(), PlanarCoordinates(), two_materials(), 0.1, 3);
  const fs::path path = dir_ / "particles.csv";
  export_particles_csv(read_snapshot(snapshot), path);

  const auto lines = split(read_text(path), '\n');
  ASSERT_EQ(lines.size(), 3u);
  const auto header = split(lines[0], ',');
  auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return static_cast<std::size_t>(at - header.begin());
  };
  const Particles p = two_particles();
  const auto errors = volume_errors(two_square_mesh(), PlanarCoordinates(), p);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto row = split(lines[i + 1], ',');
    ASSERT_EQ(row.size(), header.size());
    auto value = [&](const std::string& name) {
      return std::strtod(row[column(name)].c_str(), nullptr);
    };
    EXPECT_EQ(value("x"), p.x[i]);
    EXPECT_EQ(value("y"), p.y[i]);
    EXPECT_EQ(value("u"), p.u[i]);
    EXPECT_EQ(value("v"), p.v[i]);
    EXPECT_EQ(row[column("material")], std::to_string(p.material[i]));
    EXPECT_EQ(value("mass"), p.mass[i]);
    EXPECT_EQ(value("density"), p.density[i]);
    EXPECT_EQ(value("pressure"), p.pressure[i]);
    EXPECT_EQ(value("internal_energy"), p.internal_energy[i]);
    EXPECT_EQ(value("volume_error"), errors[i]);
  }
}

struct PngHeader {
  bool signature_ok = false;
  std::uint32_t width = 0, height = 0;
};

PngHeader read_png_header(const fs::path& path) {
  const std::string bytes = read_text(path);
  PngHeader header;
  if (bytes.size() < 24) return header;
  header.signature_ok =
      bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 && bytes.compare(12, 4, "IHDR") == 0;
  auto big_endian = [&](std::size_t at) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i)
      value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
    return value;
  };
  header.width = big_endian(16);
  header.height = big_endian(20);
  return header;
}

TEST_F(IoTest, PngHasSignatureAndLayoutSize) {
  const Particles p = two_particles();
  RenderOptions options;
  options.title = "density  t = 0.2";
  options.map_width_pixels = 400;
  const fs::path path = dir_ / "density.png";
  render_cell_field_png(path, two_square_mesh(), two_square_domain(), p.density, options);

  const PngHeader header = read_png_header(path);
  EXPECT_TRUE(header.signature_ok);
  const ImageSize size = rendered_image_size(two_square_domain(), options);
  EXPECT_EQ(header.width, static_cast<std::uint32_t>(size.width));
  EXPECT_EQ(header.height, static_cast<std::uint32_t>(size.height));
  EXPECT_GT(size.width, 400);       // map plus colour bar
  EXPECT_GE(size.height, 200 + 44);  // the 2:1 domain's 200-pixel map plus the title band
}

TEST_F(IoTest, PngLogScaleWithBlankedVoid) {
  const Particles p = two_particles();
  RenderOptions options;
  options.title = "internal_energy";
  options.map_width_pixels = 100;
  options.log_scale = true;
  options.blank_cells = p.is_void;
  const fs::path path = dir_ / "energy.png";
  render_cell_field_png(path, two_square_mesh(), two_square_domain(), p.internal_energy, options);
  EXPECT_TRUE(read_png_header(path).signature_ok);
}

TEST_F(IoTest, PngOfFieldWithNothingToColourIsInputError) {
  const std::vector<double> negative = {-1.0, -2.0};
  const fs::path path = dir_ / "negative.png";
  RenderOptions options;
  options.title = "pressure";
  options.log_scale = true;
  EXPECT_THROW(render_cell_field_png(path, two_square_mesh(), two_square_domain(), negative,
                                     options),
               InputError);
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(IoTest, ReadingMissingSnapshotIsInputErrorNamingFile) {
  const fs::path path = dir_ / "no_such_snapshot.h5";
  try {
    read_snapshot(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(IoTest, ReadingFileThatIsNotASnapshotIsInputErrorNamingFile) {
  const fs::path text = dir_ / "notes.h5";
  std::ofstream(text) << "not HDF5\n";
  const fs::path foreign = dir_ / "foreign.h5";
  H5Fclose(H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  for (const fs::path& path : {text, foreign}) {
    try {
      read_snapshot(path);
      ADD_FAILURE() << "expected InputError for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
}

TEST_F(IoTest, SnapshotInMissingDirectoryIsInputErrorAndLeavesNothing) {
  const fs::path path = dir_ / "missing" / "snapshot.h5";
  try {
    write_snapshot(path, two_particles(), two_square_mesh(), PlanarCoordinates(), two_materials(), 0.0, 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

TEST_F(IoTest, RewritingSnapshotReplacesItWhole) {
  const fs::path path = dir_ / "snapshot.h5";
  Particles p = two_particles();
  write_snapshot(path, p, two_square_mesh(), PlanarCoordinates(), two_materials(), 0.0, 0);
  p.density = {4.0, 5.0};
  write_snapshot(path, p, two_square_mesh(), PlanarCoordinates(), two_materials(), 1.0, 1);
  const SnapshotData data = read_snapshot(path);
  EXPECT_EQ(data.step, 1);
  EXPECT_EQ(data.particles.density, p.density);
}

}  // namespace
}  // namespace tessera
