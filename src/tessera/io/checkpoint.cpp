#include "tessera/io/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/hdf5_file.hpp"

namespace tessera {

namespace {

namespace fs = std::filesystem;
using namespace hdf5;

// 2: particle ids, the ghost map, the boundary flow; 3: the problem's fingerprint;
// 4: the particles' failed flags (spall)
constexpr int kCheckpointVersion = 6;  // 5: power weights; 6: vertex offsets

template <class Owner, class T>
using Column = std::pair<const char*, std::vector<T> Owner::*>;

constexpr Column<Mesh, double> kMeshDoubles[] = {
    {"ghost_shift_x", &Mesh::ghost_shift_x},   {"ghost_shift_y", &Mesh::ghost_shift_y},
    {"cell_area", &Mesh::cell_area},           {"face_length", &Mesh::face_length},
    {"face_normal_x", &Mesh::face_normal_x},   {"face_normal_y", &Mesh::face_normal_y},
    {"face_mid_x", &Mesh::face_mid_x},         {"face_mid_y", &Mesh::face_mid_y},
    {"vertex_x", &Mesh::vertex_x},             {"vertex_y", &Mesh::vertex_y},
    {"vertex_weight", &Mesh::vertex_weight},   {"vertex_offset_x", &Mesh::vertex_offset_x},
    {"vertex_offset_y", &Mesh::vertex_offset_y}};

constexpr Column<Mesh, int> kMeshInts[] = {
    {"ghost_source", &Mesh::ghost_source},         {"face_left", &Mesh::face_left},
    {"face_right", &Mesh::face_right},             {"face_vertex_a", &Mesh::face_vertex_a},
    {"face_vertex_b", &Mesh::face_vertex_b},       {"cell_face_offset", &Mesh::cell_face_offset},
    {"cell_faces", &Mesh::cell_faces},             {"vertex_point", &Mesh::vertex_point},
    {"vertex_cluster", &Mesh::vertex_cluster}};

constexpr Column<Mesh, std::uint8_t> kMeshFlags[] = {
    {"ghost_mirror_x", &Mesh::ghost_mirror_x}, {"ghost_mirror_y", &Mesh::ghost_mirror_y},
    {"ghost_flip_u", &Mesh::ghost_flip_u},     {"ghost_flip_v", &Mesh::ghost_flip_v},
    {"ghost_boundary", &Mesh::ghost_boundary}, {"ghost_side", &Mesh::ghost_side}};

constexpr std::pair<const char*, std::array<double, 4> BoundaryFlow::*> kFlowColumns[] = {
    {"mass", &BoundaryFlow::mass},
    {"momentum_x", &BoundaryFlow::momentum_x},
    {"momentum_y", &BoundaryFlow::momentum_y},
    {"energy", &BoundaryFlow::energy}};

std::vector<std::uint8_t> constraint_codes(const std::vector<VertexConstraint>& constraints) {
  std::vector<std::uint8_t> codes(constraints.size());
  std::transform(constraints.begin(), constraints.end(), codes.begin(),
                 [](VertexConstraint c) { return static_cast<std::uint8_t>(c); });
  return codes;
}

std::vector<VertexConstraint> constraints_from_codes(const std::vector<std::uint8_t>& codes) {
  std::vector<VertexConstraint> constraints(codes.size());
  for (std::size_t i = 0; i < codes.size(); ++i) {
    if (codes[i] > static_cast<std::uint8_t>(VertexConstraint::corner))
      throw std::runtime_error("/mesh/vertex_constraint holds an unknown constraint");
    constraints[i] = static_cast<VertexConstraint>(codes[i]);
  }
  return constraints;
}

template <class T, class Member>
std::vector<T> column_of(const std::vector<OutputProgress::Snapshot>& snapshots, Member member) {
  std::vector<T> column;
  for (const auto& s : snapshots) column.push_back(s.*member);
  return column;
}

void write_file(const fs::path& path, const SimulationStateView& s, const OutputProgress& o) {
  const SimulationCounters& counters = s.counters;
  Handle file = create_file(path.string());
  write_attribute(file, "tessera_checkpoint", kCheckpointVersion);
  write_attribute(file, "time", counters.time);
  write_attribute(file, "last_dt", counters.last_dt);
  write_attribute(file, "last_allowed_dt", counters.last_allowed_dt);
  write_attribute(file, "plastic_work", counters.plastic_work);
  write_attribute(file, "steps", counters.steps);
  write_attribute(file, "rebuilds", counters.rebuilds);
  write_attribute(file, "steps_since_rebuild", counters.steps_since_rebuild);
  write_attribute(file, "void_removed", counters.void_removed);
  write_attribute(file, "void_added", counters.void_added);
  write_attribute(file, "particles_merged", counters.particles_merged);
  write_attribute(file, "outflow_removed", counters.outflow_removed);

  create_group(file, "/boundary_flow");
  for (const auto& [name, member] : kFlowColumns) {
    const std::array<double, 4>& values = counters.boundary_flow.*member;
    write_vector(file, fmt::format("/boundary_flow/{}", name), std::vector<double>(values.begin(), values.end()));
  }

  create_group(file, "/particles");
  {
    Handle particles = open_group(file, "/particles");
    write_attribute(particles, "next_id", s.particles.next_id);
  }
  for_each_particle_array(s.particles, [&](const char* name, const auto& values) {
    write_vector(file, fmt::format("/particles/{}", name), values);
  });

  create_group(file, "/mesh");
  Handle mesh = open_group(file, "/mesh");
  write_attribute(mesh, "n_cells", static_cast<long>(s.mesh.n_cells));
  for (const auto& [name, member] : kMeshDoubles)
    write_vector(file, fmt::format("/mesh/{}", name), s.mesh.*member);
  for (const auto& [name, member] : kMeshInts)
    write_vector(file, fmt::format("/mesh/{}", name), s.mesh.*member);
  for (const auto& [name, member] : kMeshFlags)
    write_vector(file, fmt::format("/mesh/{}", name), s.mesh.*member);
  write_vector(file, "/mesh/vertex_constraint", constraint_codes(s.mesh.vertex_constraint));

  create_group(file, "/points");
  write_vector(file, "/points/x", s.points.x);
  write_vector(file, "/points/y", s.points.y);

  create_group(file, "/output");
  Handle output = open_group(file, "/output");
  write_attribute(output, "next_history", o.next_history);
  write_attribute(output, "next_snapshot", o.next_snapshot);
  write_attribute(output, "next_checkpoint", o.next_checkpoint);
  write_attribute(output, "history_bytes", static_cast<long>(o.history_bytes));
  write_attribute(output, "probe_bytes", static_cast<long>(o.probe_bytes));
  write_attribute(output, "initial_mass", o.initial_mass);
  write_attribute(output, "initial_total_energy", o.initial_total_energy);
  write_attribute(output, "largest_surface_volume_error", o.largest_surface_volume_error);
  long fingerprint = 0;  // stored bit for bit in a signed 64-bit attribute
  std::memcpy(&fingerprint, &o.problem_fingerprint, sizeof fingerprint);
  write_attribute(output, "problem_fingerprint", fingerprint);
  using Snapshot = OutputProgress::Snapshot;
  write_vector(file, "/output/snapshot_time", column_of<double>(o.snapshots, &Snapshot::time));
  write_vector(file, "/output/snapshot_step", column_of<long>(o.snapshots, &Snapshot::step));
  write_vector(file, "/output/snapshot_cells", column_of<long>(o.snapshots, &Snapshot::cells));
  write_vector(file, "/output/snapshot_vertices",
               column_of<long>(o.snapshots, &Snapshot::vertices));
  write_vector(file, "/output/snapshot_topology",
               column_of<long>(o.snapshots, &Snapshot::topology_length));
}

Checkpoint read_file(hid_t file) {
  const int version = read_attribute<int>(file, "tessera_checkpoint");
  if (version != kCheckpointVersion && version != kCheckpointVersion - 1)
    throw std::runtime_error(fmt::format("it has format version {}; this Tessera reads {}",
                                         version, kCheckpointVersion));
  Checkpoint checkpoint;
  SimulationState& s = checkpoint.simulation;
  SimulationCounters& counters = s.counters;
  counters.time = read_attribute<double>(file, "time");
  counters.last_dt = read_attribute<double>(file, "last_dt");
  // Checkpoints written before it limited the growth (the same version) have none.
  counters.last_allowed_dt = H5Aexists(file, "last_allowed_dt") > 0
                                 ? read_attribute<double>(file, "last_allowed_dt")
                                 : counters.last_dt;
  counters.plastic_work = read_attribute<double>(file, "plastic_work");
  counters.steps = read_attribute<long>(file, "steps");
  counters.rebuilds = read_attribute<long>(file, "rebuilds");
  counters.steps_since_rebuild = read_attribute<int>(file, "steps_since_rebuild");
  counters.void_removed = read_attribute<long>(file, "void_removed");
  counters.void_added = read_attribute<long>(file, "void_added");
  // Checkpoints written before particles could merge (the same version) have none.
  counters.particles_merged =
      H5Aexists(file, "particles_merged") > 0 ? read_attribute<long>(file, "particles_merged") : 0;
  counters.outflow_removed = read_attribute<long>(file, "outflow_removed");
  for (const auto& [name, member] : kFlowColumns) {
    const auto values = read_vector<double>(file, fmt::format("/boundary_flow/{}", name), 4);
    std::copy(values.begin(), values.end(), (counters.boundary_flow.*member).begin());
  }

  const std::size_t n = read_vector<double>(file, "/particles/x").size();
  for_each_particle_array(s.particles, [&](const char* name, auto& values) {
    using Element = typename std::decay_t<decltype(values)>::value_type;
    if (version < 5 && std::string_view(name) == "power_weight") {
      values.assign(n, Element{0});  // before power weights, every cell was a Voronoi cell
      return;
    }
    values = read_vector<Element>(file, fmt::format("/particles/{}", name), n);
  });
  {
    Handle particles = open_group(file, "/particles");
    s.particles.next_id = read_attribute<long>(particles, "next_id");
  }

  Handle mesh = open_group(file, "/mesh");
  s.mesh.n_cells = static_cast<std::size_t>(read_attribute<long>(mesh, "n_cells"));
  if (s.mesh.n_cells != n) throw std::runtime_error("/mesh does not have one cell per particle");
  for (const auto& [name, member] : kMeshDoubles)
    s.mesh.*member = read_vector<double>(file, fmt::format("/mesh/{}", name));
  for (const auto& [name, member] : kMeshInts)
    s.mesh.*member = read_vector<int>(file, fmt::format("/mesh/{}", name));
  for (const auto& [name, member] : kMeshFlags)
    s.mesh.*member = read_vector<std::uint8_t>(file, fmt::format("/mesh/{}", name));
  s.mesh.vertex_constraint =
      constraints_from_codes(read_vector<std::uint8_t>(file, "/mesh/vertex_constraint"));
  mark_cells_touching_ghosts(s.mesh);
  s.points.x = read_vector<double>(file, "/points/x", s.mesh.n_points());
  s.points.y = read_vector<double>(file, "/points/y", s.mesh.n_points());

  OutputProgress& o = checkpoint.output;
  Handle output = open_group(file, "/output");
  o.next_history = read_attribute<double>(output, "next_history");
  o.next_snapshot = read_attribute<double>(output, "next_snapshot");
  o.next_checkpoint = read_attribute<double>(output, "next_checkpoint");
  o.history_bytes = static_cast<std::uintmax_t>(read_attribute<long>(output, "history_bytes"));
  o.probe_bytes = static_cast<std::uintmax_t>(read_attribute<long>(output, "probe_bytes"));
  o.initial_mass = read_attribute<double>(output, "initial_mass");
  o.initial_total_energy = read_attribute<double>(output, "initial_total_energy");
  o.largest_surface_volume_error = read_attribute<double>(output, "largest_surface_volume_error");
  const long fingerprint = read_attribute<long>(output, "problem_fingerprint");
  std::memcpy(&o.problem_fingerprint, &fingerprint, sizeof fingerprint);
  const auto times = read_vector<double>(file, "/output/snapshot_time");
  const auto steps = read_vector<long>(file, "/output/snapshot_step", times.size());
  const auto cells = read_vector<long>(file, "/output/snapshot_cells", times.size());
  const auto vertices = read_vector<long>(file, "/output/snapshot_vertices", times.size());
  const auto topology = read_vector<long>(file, "/output/snapshot_topology", times.size());
  for (std::size_t k = 0; k < times.size(); ++k)
    o.snapshots.push_back({times[k], steps[k], cells[k], vertices[k], topology[k]});
  return checkpoint;
}

}  // namespace

void write_checkpoint(const fs::path& path, const SimulationStateView& simulation,
                      const OutputProgress& output) {
  write_atomically(path, "checkpoint",
                   [&](const fs::path& temporary) { write_file(temporary, simulation, output); });
}

Checkpoint read_checkpoint(const fs::path& path) {
  if (!fs::exists(path))
    throw InputError(fmt::format("checkpoint file '{}' does not exist", path.string()));
  try {
    Handle file = open_file(path.string());
    return read_file(file);
  } catch (const std::runtime_error& e) {
    throw InputError(
        fmt::format("'{}' is not a readable Tessera checkpoint: {}", path.string(), e.what()));
  }
}

}  // namespace tessera
