#pragma once
// Snapshots: one HDF5 file per output time holding the particle state and the Voronoi polygons,
// plus an XDMF index (snapshots.xdmf) through which ParaView reads the series.
//
// File layout (format "tessera-snapshot", version 1):
//   /                  attributes format, format_version, time [s], step
//   /fields/<name>     one entry per particle: x, y, u, v, mass, density, pressure,
//                      internal_energy, sound_speed, deviatoric_xx, deviatoric_yy,
//                      deviatoric_xy, plastic_strain, volume_error (double), material (int32),
//                      is_void (uint8); velocity (n x 3: u, v, 0, for ParaView's vectors)
//   /mesh/vertices     n_vertices x 2 Voronoi vertex coordinates
//   /mesh/topology     XDMF "Mixed" connectivity: per cell 3 (polygon), vertex count, vertex ids
//   /materials/names   the material table's names, indexed by /fields/material
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/io/cell_polygons.hpp"
#include "tessera/material/material.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

// What a snapshot file holds, as read back (by `tessera export` and `tessera render`).
struct SnapshotData {
  double time = 0.0;  // [s]
  long step = 0;
  Particles particles;
  std::vector<double> volume_error;  // eq. (46), per particle
  std::vector<double> temperature;   // [K], NaN where the material has no specific heat
  std::vector<double> yield_ratio;   // the yield criterion over the flow stress, NaN without strength
  std::vector<std::string> material_names;
  CellPolygons cells;  // the Voronoi polygons, from /mesh
};

// What the XDMF index needs to describe one written snapshot.
struct SnapshotInfo {
  std::filesystem::path file;
  double time = 0.0;
  long step = 0;
  std::size_t n_cells = 0;
  std::size_t n_vertices = 0;
  std::size_t topology_length = 0;  // entries of /mesh/topology
};

// Writes the snapshot to a temporary file next to `path` and renames it into place, so a crash
// never leaves a half-written snapshot. Throws InputError naming the file on failure. The
// volumetric errors are measured in the run's geometry (`coordinates`).
SnapshotInfo write_snapshot(const std::filesystem::path& path, const Particles& particles,
                            const Mesh& mesh, const Coordinates& coordinates,
                            const MaterialTable& materials, double time, long step);

// Throws InputError naming the file if it is missing, not HDF5, or not a Tessera snapshot.
SnapshotData read_snapshot(const std::filesystem::path& path);

// The time [s] a snapshot holds, read from its root attribute alone; throws as read_snapshot.
double read_snapshot_time(const std::filesystem::path& path);

// A run directory's snapshots, snapshot_NNNNN.h5, in the order of their numbers (the failure
// and stopped snapshots are not among them); empty when there are none.
std::vector<std::filesystem::path> run_snapshots(const std::filesystem::path& directory);

// The XDMF index of a run's snapshots: a temporal collection of polygon grids with
// cell-centred fields. Every add() rewrites the index atomically, so ParaView can open it
// while the run continues.
class SnapshotSeries {
 public:
  explicit SnapshotSeries(std::filesystem::path xdmf_path);
  void add(const SnapshotInfo& snapshot);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<SnapshotInfo> snapshots_;
};

}  // namespace tessera
