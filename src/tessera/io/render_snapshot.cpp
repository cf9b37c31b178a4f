#include "tessera/io/render_snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
                         const std::filesystem::path& png, RenderOptions options,
                         const std::optional<Domain>& window) {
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
  if (!window) {
    render_cell_field_png(png, data.cells, bounding_box(data.cells), values, options);
    return;
  }
  if (!(window->x_min < window->x_max) || !(window->y_min < window->y_max))
    throw InputError(fmt::format("--window {},{},{},{}: needs x0 < x1 and y0 < y1", window->x_min,
                                 window->x_max, window->y_min, window->y_max));
  // The colour bar of the cells in the window (their particles), unless the options fix it.
  if (!std::isfinite(options.range_low) || !std::isfinite(options.range_high)) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const bool counts = !p.is_void[i] && std::isfinite(values[i]) &&
                          (!options.log_scale || values[i] > 0.0) &&
                          p.x[i] >= window->x_min && p.x[i] <= window->x_max &&
                          p.y[i] >= window->y_min && p.y[i] <= window->y_max;
      if (!counts) continue;
      low = std::min(low, values[i]);
      high = std::max(high, values[i]);
    }
    if (!(low <= high))
      throw InputError(fmt::format("--window {},{},{},{}: no particle of '{}' with a {} value "
                                   "lies in it",
                                   window->x_min, window->x_max, window->y_min, window->y_max,
                                   snapshot.string(), field));
    if (low == high) high = low + std::max(1e-12, std::abs(low) * 1e-9);  // a uniform field
    options.range_low = low;
    options.range_high = high;
  }
  render_cell_field_png(png, data.cells, *window, values, options);
}

}  // namespace tessera
