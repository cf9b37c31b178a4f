#pragma once
// `tessera render`: a picture of one field of a snapshot file (io/png_render.hpp), with the
// material interfaces and free surfaces the snapshot's materials and void flags give.
#include <filesystem>
#include <optional>
#include <string>

#include "tessera/core/domain.hpp"
#include "tessera/io/png_render.hpp"

namespace tessera {

// `field` is a name of diagnostics/particle_fields.hpp. `options` says how to draw (size, log
// scale, mesh, contours); the title, unit, void cells and materials come from the snapshot.
// With a `window` only that part of the domain is drawn, and the colour bar (unless the options
// fix it) spans the cells whose particles lie in it. Throws InputError naming the field (and
// the allowed names), the file or the window when it cannot.
void render_snapshot_png(const std::filesystem::path& snapshot, const std::string& field,
                         const std::filesystem::path& png, RenderOptions options,
                         const std::optional<Domain>& window = std::nullopt);

}  // namespace tessera
