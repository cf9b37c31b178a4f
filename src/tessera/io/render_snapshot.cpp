#include "tessera/io/render_snapshot.hpp"

#include <vector>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/diagnostics/particle_fields.hpp"
#include "tessera/io/snapshot.hpp"

namespace tessera {

namespace {
// Not a particle field: the snapshot's own V_ERR of eq. (46), which needs the cells' areas.
constexpr const char* kVolumeError = "volume_error";
}  // namespace

void render_snapshot_png(const std::filesystem::path& snapshot, const std::string& field,
                         const std::filesystem::path& png, RenderOptions options) {
  const auto chosen = find_particle_field(field);
  if (!chosen && field != kVolumeError)
    throw InputError(fmt::format("--field {}: unknown field (allowed: {}, {})", field,
                                 particle_field_names(), kVolumeError));
  const SnapshotData data = read_snapshot(snapshot);
  if (data.particles.size() == 0)
    throw InputError(fmt::format("'{}' holds no particles to draw", snapshot.string()));
  const Particles& p = data.particles;
  std::vector<double> values(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    values[i] = chosen ? chosen->value(p, i) : 100.0 * data.volume_error[i];  // eq. (46), %

  options.title = fmt::format("{}  t = {:.4g} s", field, data.time);
  options.unit = chosen ? chosen->unit : "%";
  options.blank_cells = p.is_void;
  options.cell_material = p.material;
  render_cell_field_png(png, data.cells, bounding_box(data.cells), values, options);
}

}  // namespace tessera
