#pragma once
// `tessera render`: a picture of one field of a snapshot file (io/png_render.hpp), with the
// material interfaces and free surfaces the snapshot's materials and void flags give.
#include <filesystem>
#include <string>

#include "tessera/io/png_render.hpp"

namespace tessera {

// `field` is a name of diagnostics/particle_fields.hpp. `options` says how to draw (size, log
// scale, mesh, contours); the title, unit, void cells and materials come from the snapshot. Throws
// InputError naming the field (and the allowed names) or the file when it cannot.
void render_snapshot_png(const std::filesystem::path& snapshot, const std::string& field,
                         const std::filesystem::path& png, RenderOptions options);

}  // namespace tessera
