#pragma once
// Pictures of a run, like the paper's Figs. 8 and 12-14: a cell-centred field painted on the
// Voronoi polygons with a viridis colour bar labelled with its unit, material interfaces and
// free surfaces as heavy black lines, optionally the mesh and contour lines, written as a PNG.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/io/cell_polygons.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

struct RenderOptions {
  std::string title;           // e.g. "density  t = 0.2 s"
  std::string unit;            // the colour bar's label, e.g. "kg/m^3"
  int map_width_pixels = 800;  // the domain's width on the image; its height keeps the aspect
  bool log_scale = false;      // colour by log10(value); non-positive values get the lowest colour
  std::span<const std::uint8_t> blank_cells;  // per cell, 1 = paint grey (void); empty = none
  // Per cell; empty = one material. An edge between cells of different materials, or between
  // a blank and a painted cell (a free surface), is drawn as a heavy black line.
  std::span<const int> cell_material;
  bool draw_mesh = false;  // thin lines on every cell edge
  // > 0: contour lines where the field (its log10, on a log scale) is a multiple of this,
  // linear along the Delaunay edges between the centroids of neighbouring painted cells.
  double contour_interval = 0.0;
  // Both finite: the colour bar runs from range_low to range_high (values outside take its end
  // colours), the same for every picture of a series; otherwise it spans the field's values.
  // range_low < range_high, both > 0 on a log scale.
  double range_low = std::numeric_limits<double>::quiet_NaN();
  double range_high = std::numeric_limits<double>::quiet_NaN();
  // Non-empty: the values are indices into these names (materials), each drawn in its own
  // colour with a legend of the names in place of the colour bar (and "void" for blank cells).
  std::vector<std::string> category_names;
};

struct ImageSize {
  int width = 0, height = 0;  // [pixels]
};

// The size of the image render_cell_field_png makes: the map plus title band and colour bar.
ImageSize rendered_image_size(const Domain& domain, const RenderOptions& options);

// Paints values[c] on the polygon of every cell c, coloured between the smallest and largest
// finite (positive, for a log scale) value of the cells not blanked, or over the options' range. The PNG is written to a
// temporary file and renamed into place; throws InputError naming the file when it cannot be
// written, there is no value to colour by, the range is not low < high (both positive on a log
// scale), or the contour interval would draw more than 1000 levels.
void render_cell_field_png(const std::filesystem::path& path, const CellPolygons& cells,
                           const Domain& domain, std::span<const double> values,
                           const RenderOptions& options);

// The same for the live mesh.
void render_cell_field_png(const std::filesystem::path& path, const Mesh& mesh,
                           const Domain& domain, std::span<const double> values,
                           const RenderOptions& options);

}  // namespace tessera
