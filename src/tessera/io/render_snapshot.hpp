#pragma once
// `tessera render`: a picture of one field of a snapshot file (io/png_render.hpp), with the
// material interfaces and free surfaces the snapshot's materials and void flags give.
#include <cstddef>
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

// `tessera render RUN_DIRECTORY --time T`: the run's snapshot whose time is nearest T. Throws
// InputError when the directory holds no snapshot.
std::filesystem::path snapshot_nearest(const std::filesystem::path& directory, double time);

// `tessera render RUN_DIRECTORY` (a movie's frames): every snapshot of the run drawn into the
// directory `frames` as <field>_NNNNN.png, NNNNN the snapshot's number, all on one colour bar
// (the options' range, or the field's over the whole series, in the window if one is given).
// Returns how many frames it wrote.
std::size_t render_run_sequence(const std::filesystem::path& directory, const std::string& field,
                                const std::filesystem::path& frames, RenderOptions options,
                                const std::optional<Domain>& window = std::nullopt);

}  // namespace tessera
