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

// Not particle fields: what the snapshot holds beside the particles' state (V_ERR of eq. 46
// needs the cells' areas, temperature and yield ratio the materials' models).
struct SnapshotField {
  const char* name;
  const char* unit;
  std::vector<double> SnapshotData::*values;
  double scale;  // to the unit drawn
};
constexpr SnapshotField kSnapshotFields[] = {
    {"volume_error", "%", &SnapshotData::volume_error, 100.0},
    {"temperature", "K", &SnapshotData::temperature, 1.0},
    {"yield_ratio", "-", &SnapshotData::yield_ratio, 1.0}};

const SnapshotField* find_snapshot_field(const std::string& field) {
  for (const SnapshotField& f : kSnapshotFields)
    if (field == f.name) return &f;
  return nullptr;
}

std::optional<ParticleField> checked_field(const std::string& field) {
  const auto chosen = find_particle_field(field);
  if (!chosen && !find_snapshot_field(field)) {
    std::string names = particle_field_names();
    for (const SnapshotField& f : kSnapshotFields) names += fmt::format(", {}", f.name);
    throw InputError(fmt::format("--field {}: unknown field (allowed: {})", field, names));
  }
  return chosen;
}

std::vector<double> field_values(const SnapshotData& data, const std::string& field,
                                 const std::optional<ParticleField>& chosen) {
  const Particles& p = data.particles;
  std::vector<double> values(p.size());
  const SnapshotField* own = chosen ? nullptr : find_snapshot_field(field);
  for (std::size_t i = 0; i < p.size(); ++i)
    values[i] = chosen ? chosen->value(p, i) : own->scale * (data.*own->values)[i];
  return values;
}

void check_window(const Domain& window) {
  if (!(window.x_min < window.x_max) || !(window.y_min < window.y_max))
    throw InputError(fmt::format("--window {},{},{},{}: needs x0 < x1 and y0 < y1", window.x_min,
                                 window.x_max, window.y_min, window.y_max));
}

// The lowest and highest value of the material cells (whose particles lie in the window, if
// any) that the colour bar can show; low > high when there is none.
void widen_range(const SnapshotData& data, const std::vector<double>& values,
                 const RenderOptions& options, const std::optional<Domain>& window, double& low,
                 double& high) {
  const Particles& p = data.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool inside = !window || (p.x[i] >= window->x_min && p.x[i] <= window->x_max &&
                                    p.y[i] >= window->y_min && p.y[i] <= window->y_max);
    if (p.is_void[i] || !inside || !std::isfinite(values[i]) || (options.log_scale && values[i] <= 0.0))
      continue;
    low = std::min(low, values[i]);
    high = std::max(high, values[i]);
  }
}

bool range_fixed(const RenderOptions& options) {
  return std::isfinite(options.range_low) && std::isfinite(options.range_high);
}

void fix_range(double low, double high, const std::string& where, const std::string& field,
               RenderOptions& options) {
  if (!(low <= high))
    throw InputError(fmt::format("{}: no particle with a {} value to draw", where, field));
  if (low == high) high = low + std::max(1e-12, std::abs(low) * 1e-9);  // a uniform field
  options.range_low = low;
  options.range_high = high;
}

void draw(const SnapshotData& data, const std::string& field, const std::optional<ParticleField>& chosen,
          const std::vector<double>& values, const std::filesystem::path& png, RenderOptions options,
          const std::optional<Domain>& window) {
  const Particles& p = data.particles;
  options.title = fmt::format("{}  t = {:.4g} s", field, data.time);
  options.unit = chosen ? chosen->unit : find_snapshot_field(field)->unit;
  options.blank_cells = p.is_void;
  options.cell_material = p.material;
  if (chosen && chosen->name == "material") options.category_names = data.material_names;
  render_cell_field_png(png, data.cells, window ? *window : bounding_box(data.cells), values, options);
}

SnapshotData read_drawable(const std::filesystem::path& snapshot) {
  SnapshotData data = read_snapshot(snapshot);
  if (data.particles.size() == 0)
    throw InputError(fmt::format("'{}' holds no particles to draw", snapshot.string()));
  return data;
}

}  // namespace

void render_snapshot_png(const std::filesystem::path& snapshot, const std::string& field,
                         const std::filesystem::path& png, RenderOptions options,
                         const std::optional<Domain>& window) {
  const auto chosen = checked_field(field);
  if (window) check_window(*window);
  const SnapshotData data = read_drawable(snapshot);
  const std::vector<double> values = field_values(data, field, chosen);
  // In a window the colour bar spans the cells in it, unless the options fix it.
  if (window && !range_fixed(options)) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    widen_range(data, values, options, window, low, high);
    fix_range(low, high,
              fmt::format("--window {},{},{},{} of '{}'", window->x_min, window->x_max,
                          window->y_min, window->y_max, snapshot.string()),
              field, options);
  }
  draw(data, field, chosen, values, png, options, window);
}

std::filesystem::path snapshot_nearest(const std::filesystem::path& directory, double time) {
  const auto snapshots = run_snapshots(directory);
  if (snapshots.empty())
    throw InputError(fmt::format("'{}' holds no snapshot_NNNNN.h5 files", directory.string()));
  std::filesystem::path nearest;
  double distance = std::numeric_limits<double>::infinity();
  for (const auto& snapshot : snapshots) {
    const double d = std::abs(read_snapshot_time(snapshot) - time);
    if (d < distance) {
      distance = d;
      nearest = snapshot;
    }
  }
  return nearest;
}

std::size_t render_run_sequence(const std::filesystem::path& directory, const std::string& field,
                                const std::filesystem::path& frames, RenderOptions options,
                                const std::optional<Domain>& window) {
  const auto chosen = checked_field(field);
  if (window) check_window(*window);
  const auto snapshots = run_snapshots(directory);
  if (snapshots.empty())
    throw InputError(fmt::format("'{}' holds no snapshot_NNNNN.h5 files", directory.string()));
  // One colour bar for every frame: the options' or the field's over the whole series.
  if (!range_fixed(options)) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const auto& snapshot : snapshots) {
      const SnapshotData data = read_drawable(snapshot);
      widen_range(data, field_values(data, field, chosen), options, window, low, high);
    }
    fix_range(low, high, fmt::format("the snapshots of '{}'", directory.string()), field, options);
  }
  std::error_code error;
  std::filesystem::create_directories(frames, error);
  if (error)
    throw InputError(fmt::format("cannot make the frames directory '{}': {}", frames.string(),
                                 error.message()));
  for (const auto& snapshot : snapshots) {
    const SnapshotData data = read_drawable(snapshot);
    const std::string number = snapshot.stem().string().substr(9);  // snapshot_NNNNN
    draw(data, field, chosen, field_values(data, field, chosen),
         frames / fmt::format("{}_{}.png", field, number), options, window);
  }
  return snapshots.size();
}

}  // namespace tessera
