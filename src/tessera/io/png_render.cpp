#include "tessera/io/png_render.hpp"

#include "tessera/io/atomic_file.hpp"
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <system_error>
#include <unordered_map>
#include <utility>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/io/contour_lines.hpp"

namespace tessera {

namespace {

namespace fs = std::filesystem;

// Layout [pixels].
constexpr int margin = 16;
constexpr int title_band = 44;
constexpr int bar_gap = 24;
constexpr int bar_width = 20;
constexpr int label_width = 96;
constexpr int min_bar_height = 80;
constexpr double title_font_size = 18.0;
constexpr double label_font_size = 13.0;
constexpr double interface_line_width = 3.0;
constexpr double mesh_line_width = 0.8;
constexpr double contour_line_width = 1.0;

struct Rgb {
  double r, g, b;
};

// matplotlib's viridis sampled at 0, 0.1, ..., 1 (perceptually uniform, colour-blind safe).
constexpr std::array<Rgb, 11> viridis = {{{68, 1, 84},
                                          {72, 36, 117},
                                          {65, 68, 135},
                                          {53, 95, 141},
                                          {42, 120, 142},
                                          {33, 145, 140},
                                          {34, 168, 132},
                                          {68, 191, 112},
                                          {122, 209, 81},
                                          {189, 223, 38},
                                          {253, 231, 37}}};
constexpr Rgb blank_colour = {0.85, 0.85, 0.85};
constexpr Rgb mesh_colour = {0.2, 0.2, 0.2};
constexpr Rgb contour_colour = {0.1, 0.1, 0.1};

// The colour map at t in [0, 1], components in [0, 1].
Rgb viridis_at(double t) {
  const double position = std::clamp(t, 0.0, 1.0) * (viridis.size() - 1);
  const std::size_t below = std::min(static_cast<std::size_t>(position), viridis.size() - 2);
  const double w = position - static_cast<double>(below);
  const Rgb& a = viridis[below];
  const Rgb& b = viridis[below + 1];
  return {((1 - w) * a.r + w * b.r) / 255, ((1 - w) * a.g + w * b.g) / 255,
          ((1 - w) * a.b + w * b.b) / 255};
}

// Maps field values to [0, 1] between the smallest and largest colourable value.
class ColourScale {
 public:
  ColourScale(double min, double max, bool log_scale) : min_(min), max_(max), log_(log_scale) {}
  double min() const { return min_; }
  double max() const { return max_; }
  bool log_scale() const { return log_; }
  bool colourable(double value) const { return std::isfinite(value) && (!log_ || value > 0); }
  double fraction(double value) const {
    if (log_ && value <= 0) return 0.0;
    const double lo = scaled(min_), hi = scaled(max_);
    return hi > lo ? (scaled(value) - lo) / (hi - lo) : 0.5;
  }

 private:
  double scaled(double value) const { return log_ ? std::log10(value) : value; }
  double min_, max_;
  bool log_;
};

// The domain's height on the image, keeping its aspect ratio.
int map_height_pixels(const Domain& domain, const RenderOptions& options) {
  const double height = options.map_width_pixels * domain.height() / domain.width();
  return std::max(1, static_cast<int>(std::lround(height)));
}

bool is_blank(const RenderOptions& options, std::size_t cell) {
  return !options.blank_cells.empty() && options.blank_cells[cell] != 0;
}

// The options' colour range when given, else the range over the cells that are not blanked and
// have a colourable value.
ColourScale colour_scale_of(std::span<const double> values, const RenderOptions& options) {
  if (!options.category_names.empty())  // one colour per name, whichever are present
    return ColourScale(0.0, static_cast<double>(options.category_names.size() - 1), false);
  if (std::isfinite(options.range_low) && std::isfinite(options.range_high)) {
    if (!(options.range_low < options.range_high))
      throw std::runtime_error(fmt::format("colour range {:g} to {:g}: the low end must be below "
                                           "the high",
                                           options.range_low, options.range_high));
    if (options.log_scale && options.range_low <= 0)
      throw std::runtime_error(fmt::format("colour range {:g} to {:g}: a log scale needs both "
                                           "ends positive",
                                           options.range_low, options.range_high));
    return ColourScale(options.range_low, options.range_high, options.log_scale);
  }
  const ColourScale any(0.0, 0.0, options.log_scale);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (is_blank(options, c) || !any.colourable(values[c])) continue;
    lo = std::min(lo, values[c]);
    hi = std::max(hi, values[c]);
  }
  if (lo > hi)
    throw std::runtime_error(options.log_scale ? "no positive finite value to colour by"
                                               : "no finite value to colour by");
  return ColourScale(lo, hi, options.log_scale);
}

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void set_colour(cairo_t* cr, const Rgb& colour) {
  cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
}

void draw_text(cairo_t* cr, const std::string& text, double font_size, double x, double y,
               bool centred) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font_size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_move_to(cr, centred ? x - extents.width / 2 - extents.x_bearing : x, y);
  cairo_show_text(cr, text.c_str());
}

// Image coordinates of the map: x to the right, y down, the domain's top-left corner at
// (margin, title_band).
struct MapTransform {
  const Domain& domain;
  double to_pixels;
  double x(double world_x) const { return margin + (world_x - domain.x_min) * to_pixels; }
  double y(double world_y) const { return title_band + (domain.y_max - world_y) * to_pixels; }
};

void polygon_path(cairo_t* cr, const CellPolygons& cells, std::size_t c, const MapTransform& map) {
  cairo_new_sub_path(cr);
  for (int k = cells.offset[c]; k < cells.offset[c + 1]; ++k) {
    const int vertex = cells.vertex[k];
    cairo_line_to(cr, map.x(cells.vertex_x[vertex]), map.y(cells.vertex_y[vertex]));
  }
  cairo_close_path(cr);
}

void line_path(cairo_t* cr, const MapTransform& map, double x0, double y0, double x1, double y1) {
  cairo_move_to(cr, map.x(x0), map.y(y0));
  cairo_line_to(cr, map.x(x1), map.y(y1));
}

// Fills every cell polygon; each is also stroked in its own colour so that antialiasing leaves
// no hairline seams between neighbours.
void draw_cells(cairo_t* cr, const CellPolygons& cells, std::span<const double> values,
                const RenderOptions& options, const ColourScale& scale, const MapTransform& map) {
  cairo_set_line_width(cr, 1.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_BEVEL);
  for (std::size_t c = 0; c < cells.n_cells(); ++c) {
    polygon_path(cr, cells, c, map);
    const bool blank = is_blank(options, c) || !std::isfinite(values[c]);
    set_colour(cr, blank ? blank_colour : viridis_at(scale.fraction(values[c])));
    cairo_fill_preserve(cr);
    cairo_stroke(cr);
  }
}

// Mesh lines thin out where the cells are small on the picture, so that a fine mesh does not
// paint the map over: a cell less than mesh_fade_pixels across draws its edges fainter in
// proportion, one under mesh_hidden_pixels not at all.
constexpr double mesh_hidden_pixels = 2.0, mesh_fade_pixels = 6.0;

void draw_mesh(cairo_t* cr, const CellPolygons& cells, const MapTransform& map) {
  cairo_set_line_width(cr, mesh_line_width);
  for (std::size_t c = 0; c < cells.n_cells(); ++c) {
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
    for (int k = cells.offset[c]; k < cells.offset[c + 1]; ++k) {
      const int v = cells.vertex[k];
      x_lo = std::min(x_lo, cells.vertex_x[v]);
      x_hi = std::max(x_hi, cells.vertex_x[v]);
      y_lo = std::min(y_lo, cells.vertex_y[v]);
      y_hi = std::max(y_hi, cells.vertex_y[v]);
    }
    const double across = std::max(x_hi - x_lo, y_hi - y_lo) * map.to_pixels;
    const double opacity =
        std::clamp((across - mesh_hidden_pixels) / (mesh_fade_pixels - mesh_hidden_pixels), 0.0, 1.0);
    if (opacity <= 0.0) continue;
    cairo_set_source_rgba(cr, mesh_colour.r, mesh_colour.g, mesh_colour.b, opacity);
    polygon_path(cr, cells, c, map);
    cairo_stroke(cr);
  }
}

// Whether the edge between cells a and b separates two materials, or material from void.
bool is_interface(const RenderOptions& options, std::size_t a, std::size_t b) {
  if (is_blank(options, a) != is_blank(options, b)) return true;
  return !options.cell_material.empty() && !is_blank(options, a) &&
         options.cell_material[a] != options.cell_material[b];
}

// The edges two cells share (both polygons hold its two vertices consecutively) and that
// separate materials, stroked as heavy black lines.
void draw_interfaces(cairo_t* cr, const CellPolygons& cells, const RenderOptions& options,
                     const MapTransform& map) {
  std::unordered_map<std::uint64_t, std::size_t> first_cell_of_edge;
  cairo_set_line_width(cr, interface_line_width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (std::size_t c = 0; c < cells.n_cells(); ++c) {
    const int begin = cells.offset[c], end = cells.offset[c + 1];
    for (int k = begin; k < end; ++k) {
      const int a = cells.vertex[k], b = cells.vertex[k + 1 < end ? k + 1 : begin];
      const auto key = static_cast<std::uint64_t>(std::min(a, b)) << 32 |
                       static_cast<std::uint32_t>(std::max(a, b));
      const auto [seen, first] = first_cell_of_edge.try_emplace(key, c);
      if (!first && is_interface(options, seen->second, c))
        line_path(cr, map, cells.vertex_x[a], cells.vertex_y[a], cells.vertex_x[b],
                  cells.vertex_y[b]);
    }
  }
  cairo_stroke(cr);
}

void draw_contours(cairo_t* cr, const CellPolygons& cells, std::span<const double> values,
                   const RenderOptions& options, const MapTransform& map) {
  std::vector<double> contoured(values.begin(), values.end());
  for (std::size_t c = 0; c < contoured.size(); ++c) {
    if (is_blank(options, c)) contoured[c] = std::numeric_limits<double>::quiet_NaN();
    else if (options.log_scale)
      contoured[c] = contoured[c] > 0 ? std::log10(contoured[c])
                                      : std::numeric_limits<double>::quiet_NaN();
  }
  cairo_set_line_width(cr, contour_line_width);
  set_colour(cr, contour_colour);
  for (const Segment& s : contour_segments(cells, contoured, options.contour_interval))
    line_path(cr, map, s.x0, s.y0, s.x1, s.y1);
  cairo_stroke(cr);
}

void draw_map(cairo_t* cr, const CellPolygons& cells, const Domain& domain,
              std::span<const double> values, const RenderOptions& options,
              const ColourScale& scale) {
  const MapTransform map{domain, options.map_width_pixels / domain.width()};
  cairo_save(cr);
  cairo_rectangle(cr, margin, title_band, options.map_width_pixels,
                  map_height_pixels(domain, options));
  cairo_clip(cr);
  draw_cells(cr, cells, values, options, scale, map);
  if (options.draw_mesh) draw_mesh(cr, cells, map);
  if (options.contour_interval > 0) draw_contours(cr, cells, values, options, map);
  draw_interfaces(cr, cells, options, map);
  cairo_restore(cr);
}

void draw_colour_bar(cairo_t* cr, const ColourScale& scale, const std::string& unit, int left,
                     int top, int height) {
  cairo_pattern_t* gradient = cairo_pattern_create_linear(0, top + height, 0, top);
  for (std::size_t i = 0; i < viridis.size(); ++i) {
    const double t = static_cast<double>(i) / (viridis.size() - 1);
    const Rgb colour = viridis_at(t);
    cairo_pattern_add_color_stop_rgb(gradient, t, colour.r, colour.g, colour.b);
  }
  cairo_rectangle(cr, left, top, bar_width, height);
  cairo_set_source(cr, gradient);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(gradient);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);

  const double label_x = left + bar_width + 6;
  draw_text(cr, fmt::format("{:.4g}", scale.max()), label_font_size, label_x,
            top + label_font_size, false);
  draw_text(cr, fmt::format("{:.4g}", scale.min()), label_font_size, label_x, top + height,
            false);
  draw_text(cr, scale.log_scale() ? fmt::format("{} (log)", unit) : unit,
            label_font_size, left, top - 8, false);
}

// The legend of a categorical field: a swatch of the colour of each name that some painted
// cell has, with the name beside it, top down, and the blank (void) colour when any cell is
// blank.
void draw_legend(cairo_t* cr, std::span<const double> values, const ColourScale& scale,
                 const RenderOptions& options, int left, int top, int height) {
  std::vector<std::uint8_t> present(options.category_names.size(), 0);
  for (std::size_t c = 0; c < values.size(); ++c) {
    const double k = values[c];
    if (!is_blank(options, c) && k >= 0.0 && k < static_cast<double>(present.size()))
      present[static_cast<std::size_t>(k)] = 1;
  }
  std::vector<std::pair<std::string, Rgb>> entries;
  for (std::size_t k = 0; k < options.category_names.size(); ++k)
    if (present[k])
      entries.emplace_back(options.category_names[k], viridis_at(scale.fraction(static_cast<double>(k))));
  if (std::any_of(options.blank_cells.begin(), options.blank_cells.end(), [](std::uint8_t b) { return b != 0; }))
    entries.emplace_back("void", blank_colour);
  if (entries.empty()) return;
  const double step = std::min(20.0, static_cast<double>(height) / static_cast<double>(entries.size()));
  const double swatch = std::min(14.0, step - 2.0);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double y = top + k * step;
    cairo_rectangle(cr, left, y, swatch, swatch);
    set_colour(cr, entries[k].second);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    draw_text(cr, entries[k].first, label_font_size, left + swatch + 6, y + swatch - 2, false);
  }
}

void render_to_png(const fs::path& path, const CellPolygons& cells, const Domain& domain,
                   std::span<const double> values, const RenderOptions& options,
                   const ColourScale& scale) {
  const ImageSize size = rendered_image_size(domain, options);
  const int map_width = options.map_width_pixels;
  const int bar_height = size.height - title_band - margin;

  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, size.width, size.height),
                  cairo_surface_destroy);
  Context cr(cairo_create(surface.get()), cairo_destroy);
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(cairo_status_to_string(cairo_status(cr.get())));

  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  draw_map(cr.get(), cells, domain, values, options, scale);
  if (options.category_names.empty())
    draw_colour_bar(cr.get(), scale, options.unit, margin + map_width + bar_gap, title_band,
                    bar_height);
  else
    draw_legend(cr.get(), values, scale, options, margin + map_width + bar_gap, title_band, bar_height);
  cairo_set_source_rgb(cr.get(), 0, 0, 0);
  draw_text(cr.get(), options.title, title_font_size, margin + map_width / 2.0,
            title_band - 14, true);

  cairo_surface_flush(surface.get());
  const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str());
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(cairo_status_to_string(status));
}


}  // namespace

ImageSize rendered_image_size(const Domain& domain, const RenderOptions& options) {
  const int map_height = map_height_pixels(domain, options);
  return {margin + options.map_width_pixels + bar_gap + bar_width + label_width,
          title_band + std::max(map_height, min_bar_height) + margin};
}

void render_cell_field_png(const std::filesystem::path& path, const CellPolygons& cells,
                           const Domain& domain, std::span<const double> values,
                           const RenderOptions& options) {
  assert(values.size() == cells.n_cells());
  assert(options.blank_cells.empty() || options.blank_cells.size() == cells.n_cells());
  assert(options.cell_material.empty() || options.cell_material.size() == cells.n_cells());
  assert(options.map_width_pixels > 0);
  write_atomically(path, "picture", [&](const fs::path& temporary) {
    render_to_png(temporary, cells, domain, values, options, colour_scale_of(values, options));
  });
}

void render_cell_field_png(const std::filesystem::path& path, const Mesh& mesh,
                           const Domain& domain, std::span<const double> values,
                           const RenderOptions& options) {
  render_cell_field_png(path, cell_polygons(mesh), domain, values, options);
}

}  // namespace tessera
