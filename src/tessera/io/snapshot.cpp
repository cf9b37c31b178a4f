#include "tessera/io/snapshot.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/diagnostics/volume_error.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/hdf5_file.hpp"
#include "tessera/strength/yield_criterion.hpp"

namespace tessera {

namespace {

namespace fs = std::filesystem;
using namespace hdf5;

constexpr const char* snapshot_format = "tessera-snapshot";
constexpr int snapshot_format_version = 6;  // 2: ids; 3: temperature; 4: yield_ratio; 5: failed; 6: power_weight
constexpr int xdmf_polygon = 3;  // XDMF cell type id of a polygon in a Mixed topology

template <class T>
void write_field(hid_t file, const std::string& name, const std::vector<T>& values) {
  write_vector(file, "/fields/" + name, values);
}

// A per-particle field: one-dimensional with `count` entries.
template <class T>
std::vector<T> read_field(hid_t file, const std::string& field, std::size_t count) {
  return read_vector<T>(file, "/fields/" + field, count);
}

// ---- Snapshot contents -------------------------------------------------------------------

// XDMF "Mixed" connectivity of the Voronoi polygons: per cell, 3 (polygon), the vertex count,
// then the vertex ids counter-clockwise.
std::vector<int> mixed_topology(const Mesh& mesh) {
  std::vector<int> topology;
  topology.reserve(2 * mesh.n_cells + mesh.cell_faces.size());
  for (std::size_t c = 0; c < mesh.n_cells; ++c) {
    const int begin = mesh.cell_face_offset[c], end = mesh.cell_face_offset[c + 1];
    topology.push_back(xdmf_polygon);
    topology.push_back(end - begin);
    for (int k = begin; k < end; ++k)
      topology.push_back(mesh.first_vertex(mesh.cell_faces[k], static_cast<int>(c)));
  }
  return topology;
}

std::vector<double> interleave(const std::vector<double>& first,
                               const std::vector<double>& second, std::size_t components) {
  std::vector<double> interleaved(first.size() * components, 0.0);
  for (std::size_t i = 0; i < first.size(); ++i) {
    interleaved[components * i] = first[i];
    interleaved[components * i + 1] = second[i];
  }
  return interleaved;
}

void write_snapshot_file(const fs::path& path, const Particles& p, const Mesh& mesh,
                         const Coordinates& coordinates, const std::vector<int>& topology,
                         const MaterialTable& materials, double time, long step) {
  Handle file = create_file(path.string());
  write_attribute(file, "format", std::string(snapshot_format));
  write_attribute(file, "format_version", snapshot_format_version);
  write_attribute(file, "time", time);
  write_attribute(file, "step", step);

  create_group(file, "/fields");
  for_each_particle_array(
      p, [&](const char* name, const auto& values) { write_field(file, name, values); });
  write_field(file, "volume_error", volume_errors(mesh, coordinates, p));
  std::vector<double> temperature(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    temperature[i] = materials[p.material[i]].temperature_of(p.density[i], p.internal_energy[i]);
  write_field(file, "temperature", temperature);
  // The yield criterion in use over the flow stress: 1 on yield (NaN without strength).
  std::vector<double> yield_ratio(p.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Material& m = materials[p.material[i]];
    if (p.is_void[i] || !m.has_strength()) continue;
    const double y = m.strength->yield_stress(
        {p.density[i], p.pressure[i], p.internal_energy[i], p.plastic_strain[i]});
    yield_ratio[i] = std::sqrt(1.5 * deviator_norm_squared(m.yield_criterion, p.deviatoric_xx[i],
                                                           p.deviatoric_yy[i], p.deviatoric_xy[i])) / y;
  }
  write_field(file, "yield_ratio", yield_ratio);
  // Derived for viewing: total stress sigma = -p I + s (eq. 3) and the von Mises stress.
  std::vector<double> stress_xx(p.size()), stress_yy(p.size()), von_mises(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    stress_xx[i] = -p.pressure[i] + p.deviatoric_xx[i];
    stress_yy[i] = -p.pressure[i] + p.deviatoric_yy[i];
    von_mises[i] = von_mises_stress(p.deviatoric_xx[i], p.deviatoric_yy[i], p.deviatoric_xy[i]);
  }
  write_field(file, "stress_xx", stress_xx);
  write_field(file, "stress_yy", stress_yy);
  write_field(file, "von_mises", von_mises);
  write_array(file, "/fields/velocity", interleave(p.u, p.v, 3), {p.size(), 3});

  create_group(file, "/mesh");
  write_array(file, "/mesh/vertices", interleave(mesh.vertex_x, mesh.vertex_y, 2),
              {mesh.n_vertices(), 2});
  write_array(file, "/mesh/topology", topology, {topology.size()});

  create_group(file, "/materials");
  std::vector<std::string> names;
  for (const auto& material : materials) names.push_back(material.name);
  write_strings(file, "/materials/names", names);
}

SnapshotData read_snapshot_file(hid_t file) {
  SnapshotData data;
  const int version = read_attribute<int>(file, "format_version");
  if (version > snapshot_format_version)
    throw std::runtime_error(fmt::format(
        "it has format version {}, newer than this Tessera reads ({})", version,
        snapshot_format_version));
  data.time = read_attribute<double>(file, "time");
  data.step = read_attribute<long>(file, "step");

  const std::size_t n = read_vector<double>(file, "/fields/x").size();

  Particles& p = data.particles;
  for_each_particle_array(p, [&](const char* name, auto& values) {
    using Element = typename std::decay_t<decltype(values)>::value_type;
    if (version < 2 && std::string_view(name) == "id") {
      values.resize(n);  // before ids, a snapshot's particles were known by their order
      std::iota(values.begin(), values.end(), Element{0});
      return;
    }
    if (version < 5 && std::string_view(name) == "failed") {
      values.assign(n, Element{0});  // before spall, nothing had failed
      return;
    }
    if (version < 6 && std::string_view(name) == "power_weight") {
      values.assign(n, Element{0});  // before power weights, every cell was a Voronoi cell
      return;
    }
    values = read_field<Element>(file, name, n);
  });
  data.volume_error = read_field<double>(file, "volume_error", n);
  const std::vector<double> none(n, std::numeric_limits<double>::quiet_NaN());
  data.temperature = version < 3 ? none : read_field<double>(file, "temperature", n);
  data.yield_ratio = version < 4 ? none : read_field<double>(file, "yield_ratio", n);
  data.material_names = read_strings(file, "/materials/names");
  data.cells = cell_polygons_from_mixed_topology(read_flattened<double>(file, "/mesh/vertices"),
                                                read_flattened<int>(file, "/mesh/topology"), n);
  return data;
}

// ---- XDMF index --------------------------------------------------------------------------

struct XdmfScalar {
  const char* name;
  const char* number_type;
  int precision;  // bytes
};

constexpr XdmfScalar xdmf_scalars[] = {
    {"density", "Float", 8},       {"pressure", "Float", 8},     {"internal_energy", "Float", 8},
    {"sound_speed", "Float", 8},   {"plastic_strain", "Float", 8}, {"volume_error", "Float", 8},
    {"temperature", "Float", 8},   {"yield_ratio", "Float", 8},
    {"deviatoric_xx", "Float", 8}, {"deviatoric_yy", "Float", 8}, {"deviatoric_xy", "Float", 8},
    {"stress_xx", "Float", 8},     {"stress_yy", "Float", 8},     {"von_mises", "Float", 8},
    {"id", "Int", 8},              {"material", "Int", 4},       {"is_void", "UChar", 1},
    {"failed", "UChar", 1},        {"power_weight", "Float", 8}};

std::string xml_escaped(const std::string& text) {
  std::string escaped;
  for (char ch : text) {
    switch (ch) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      default: escaped += ch;
    }
  }
  return escaped;
}

// The snapshot file as the index refers to it: relative to the index's directory.
std::string file_reference(const fs::path& snapshot, const fs::path& index) {
  const fs::path directory = index.has_parent_path() ? index.parent_path() : fs::path(".");
  const fs::path relative = fs::relative(snapshot, directory);
  return xml_escaped((relative.empty() ? fs::absolute(snapshot) : relative).generic_string());
}

void append_grid(std::string& xml, const SnapshotInfo& s, const std::string& file) {
  auto out = std::back_inserter(xml);
  fmt::format_to(out, "      <Grid Name=\"step_{}\" GridType=\"Uniform\">\n", s.step);
  fmt::format_to(out, "        <Time Value=\"{:.17g}\"/>\n", s.time);
  fmt::format_to(out,
                 "        <Topology TopologyType=\"Mixed\" NumberOfElements=\"{}\">\n"
                 "          <DataItem Dimensions=\"{}\" NumberType=\"Int\" Precision=\"4\" "
                 "Format=\"HDF\">{}:/mesh/topology</DataItem>\n"
                 "        </Topology>\n",
                 s.n_cells, s.topology_length, file);
  fmt::format_to(out,
                 "        <Geometry GeometryType=\"XY\">\n"
                 "          <DataItem Dimensions=\"{} 2\" NumberType=\"Float\" Precision=\"8\" "
                 "Format=\"HDF\">{}:/mesh/vertices</DataItem>\n"
                 "        </Geometry>\n",
                 s.n_vertices, file);
  for (const auto& scalar : xdmf_scalars)
    fmt::format_to(out,
                   "        <Attribute Name=\"{0}\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
                   "          <DataItem Dimensions=\"{1}\" NumberType=\"{2}\" Precision=\"{3}\" "
                   "Format=\"HDF\">{4}:/fields/{0}</DataItem>\n"
                   "        </Attribute>\n",
                   scalar.name, s.n_cells, scalar.number_type, scalar.precision, file);
  fmt::format_to(out,
                 "        <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Cell\">\n"
                 "          <DataItem Dimensions=\"{} 3\" NumberType=\"Float\" Precision=\"8\" "
                 "Format=\"HDF\">{}:/fields/velocity</DataItem>\n"
                 "        </Attribute>\n",
                 s.n_cells, file);
  xml += "      </Grid>\n";
}

}  // namespace

SnapshotInfo write_snapshot(const std::filesystem::path& path, const Particles& particles,
                            const Mesh& mesh, const Coordinates& coordinates,
                            const MaterialTable& materials, double time, long step) {
  assert(mesh.n_cells == particles.size());
  const std::vector<int> topology = mixed_topology(mesh);
  write_atomically(path, "snapshot", [&](const fs::path& temporary) {
    write_snapshot_file(temporary, particles, mesh, coordinates, topology, materials, time, step);
  });
  return SnapshotInfo{path, time, step, mesh.n_cells, mesh.n_vertices(), topology.size()};
}

namespace {

// Opens a snapshot file and reads from it, every failure an InputError naming the file.
template <class Read>
auto with_snapshot_file(const std::filesystem::path& path, Read read) {
  if (!fs::exists(path))
    throw InputError(fmt::format("snapshot file '{}' does not exist", path.string()));
  try {
    Handle file = open_file(path.string());
    if (read_string_attribute_or_empty(file, "format") != snapshot_format)
      throw std::runtime_error(
          fmt::format("it has no format attribute \"{}\"", snapshot_format));
    return read(file);
  } catch (const std::runtime_error& e) {
    throw InputError(
        fmt::format("'{}' is not a readable Tessera snapshot: {}", path.string(), e.what()));
  }
}

}  // namespace

SnapshotData read_snapshot(const std::filesystem::path& path) {
  return with_snapshot_file(path, [](hid_t file) { return read_snapshot_file(file); });
}

double read_snapshot_time(const std::filesystem::path& path) {
  return with_snapshot_file(path, [](hid_t file) { return read_attribute<double>(file, "time"); });
}

std::vector<std::filesystem::path> run_snapshots(const std::filesystem::path& directory) {
  std::vector<fs::path> snapshots;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    const bool numbered = name.size() == 17 && name.starts_with("snapshot_") && name.ends_with(".h5") &&
                          std::all_of(name.begin() + 9, name.begin() + 14,
                                      [](char c) { return c >= '0' && c <= '9'; });
    if (numbered) snapshots.push_back(entry.path());
  }
  std::sort(snapshots.begin(), snapshots.end());
  return snapshots;
}

SnapshotSeries::SnapshotSeries(std::filesystem::path xdmf_path) : path_(std::move(xdmf_path)) {}

void SnapshotSeries::add(const SnapshotInfo& snapshot) {
  snapshots_.push_back(snapshot);
  std::string xml =
      "<?xml version=\"1.0\" ?>\n"
      "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<Xdmf Version=\"2.0\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots_) append_grid(xml, s, file_reference(s.file, path_));
  xml +=
      "    </Grid>\n"
      "  </Domain>\n"
      "</Xdmf>\n";
  write_text_atomically(path_, "snapshot index", xml);
}

}  // namespace tessera
