#include "tessera/io/render_snapshot.hpp"

#include <vector>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/diagnostics/particle_fields.hpp"
#include "tessera/io/snapshot.hpp"

namespace tessera {

void render_snapshot_png(const std::filesystem::path& snapshot, const std::string& field,
                         const std::filesystem::path& png, RenderOptions options) {
  const auto chosen = find_particle_field(field);
  if (!chosen)
    throw InputError(fmt::format("--field {}: unknown field (allowed: {})", field,
                                 particle_field_names()));
  const SnapshotData data = read_snapshot(snapshot);
  if (data.particles.size() == 0)
    throw InputError(fmt::format("'{}' holds no particles to draw", snapshot.string()));
  const Particles& p = data.particles;
  std::vector<double> values(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) values[i] = chosen->value(p, i);

  options.title = fmt::format("{}  t = {:.4g} s", field, data.time);
  options.unit = chosen->unit;
  options.blank_cells = p.is_void;
  options.cell_material = p.material;
  render_cell_field_png(png, data.cells, bounding_box(data.cells), values, options);
}

}  // namespace tessera
