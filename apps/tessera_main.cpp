// The `tessera` command line: run a deck, check a deck, export or render a snapshot, list the
// materials library; `tessera --version`.
// Exit status: 0 success, 1 unexpected failure, 2 bad input (deck, file, arguments),
// 3 the simulation went non-physical (a health check failed), 128 + the signal number (130,
// 143) when SIGINT or SIGTERM stopped a run after it wrote its checkpoint.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/error.hpp"
#include "tessera/io/csv_export.hpp"
#include "tessera/io/history_columns.hpp"
#include "tessera/io/probes.hpp"
#include "tessera/io/render_snapshot.hpp"
#include "tessera/io/snapshot.hpp"
#include "tessera/run/run_problem.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/setup/materials_from_deck.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tessera;

constexpr int kExitFailure = 1;
constexpr int kExitInput = 2;
constexpr int kExitPhysics = 3;
constexpr int kExitSignalBase = 128;
constexpr std::size_t kCheckMeshLimit = 1000000;  // particles: check builds no larger first mesh

// A word as a POSIX shell reads it back: in single quotes unless it is plainly safe.
std::string shell_quoted(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-+=./:,@%") == std::string::npos;
  if (plain) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\"'\"'") : std::string(1, c);
  return quoted + "'";
}

// The command that continues a stopped run: the same deck, output directory and overrides.
std::string continue_command(const std::string& deck, const fs::path& directory,
                             const std::vector<std::string>& sets, bool quiet,
                             const fs::path& checkpoint) {
  std::string command = "tessera run " + shell_quoted(deck) + " -o " + shell_quoted(directory.string());
  for (const std::string& set : sets) command += " --set " + shell_quoted(set);
  if (quiet) command += " --quiet";
  return command + " --restart " + shell_quoted(checkpoint.string());
}

// Where the wall time went: each phase of the step in step order (solver/step_timings.hpp),
// then what the step does not count (outputs, set-up).
std::string phase_times(const RunSummary& s) {
  const StepTimings& t = s.timings;
  return fmt::format(
      "      wall time by phase [s]: timestep {:.3g}, face classes and gradient weights {:.3g}, "
      "hydro {:.3g}, deviatoric {:.3g}, equation of state {:.3g}, motion {:.3g}, inflow and "
      "outflow {:.3g}, convected mesh {:.3g}, rebuilds {:.3g} ({} meshes built, {} afresh); "
      "outputs and set-up {:.3g}\n"
      "      rebuilds in this run: {} scheduled (run.mesh_rebuild_every), {} on a tangled "
      "convected mesh, {} for crushed void, {} after particles came or went\n",
      t.timestep, t.coupling, t.hydro, t.deviatoric, t.thermodynamics, t.motion, t.boundaries,
      t.mesh_motion, t.mesh_rebuild, t.mesh_builds, t.fresh_triangulations,
      std::max(0.0, s.wall_seconds - t.total()), t.rebuilds_scheduled, t.rebuilds_tangled,
      t.rebuilds_crushed_void, t.rebuilds_particles_changed);
}

// The run's summary: steps, rebuilds, wall time, particle-steps per second, the energy and mass
// balance, void and outflow particles, where the wall time went, where the outputs are. `how`:
// "done" or "failed".
void print_summary(std::ostream& out, const std::string& how, const RunSummary& s,
                   const fs::path& directory) {
  out << fmt::format(
      "{}: {} steps, {} mesh rebuilds, t = {:.6g} s, {:.2f} s wall, {:.3g} particle-steps/s\n"
      "      total energy change {:.3e} (relative), mass change {:.3e}, largest surface "
      "volumetric error {:.3e}\n"
      "{}{}{}{}"
      "      outputs in {}\n",
      how, s.steps, s.rebuilds, s.time, s.wall_seconds,
      s.wall_seconds > 0 ? static_cast<double>(s.particle_steps) / s.wall_seconds : 0.0,
      s.relative_energy_error, s.relative_mass_error, s.largest_surface_volume_error,
      s.void_removed + s.void_added > 0
          ? fmt::format("      void particles: {} removed, {} added\n", s.void_removed,
                        s.void_added)
          : std::string(),
      s.particles_merged > 0
          ? fmt::format("      material particles merged: {} (crowded pairs, mesh.merge_closer_than)\n",
                        s.particles_merged)
          : std::string(),
      s.outflow_removed > 0
          ? fmt::format("      {} particles left through outflow sides (counted in the "
                        "changes above)\n",
                        s.outflow_removed)
          : std::string(),
      phase_times(s), directory.string());
}

int run_command(const std::string& deck, const std::string& output,
                const std::vector<std::string>& sets, RunOptions options) {
  const Problem problem = load_deck(deck, sets);
  const fs::path directory = output.empty() ? fs::path("out") / problem.name : fs::path(output);
  options.progress_on_terminal = isatty(STDERR_FILENO) != 0;
  RunSummary s;
  try {
    s = run_problem(problem, directory, std::cerr, options);
  } catch (const RunFailed& failure) {
    // The same summary as a finished run's, up to the failure; the error follows (main).
    print_summary(std::cout, "failed", failure.summary(), directory);
    throw;
  }
  const fs::path checkpoint = directory / "checkpoint.h5";
  if (s.stop_signal != 0) {
    std::cerr << fmt::format(
        "tessera: stopped by signal {} at step {}, t = {:.6g} s; continue with\n  {}\n",
        s.stop_signal, s.steps, s.time,
        continue_command(deck, directory, sets, options.quiet, checkpoint));
    return kExitSignalBase + s.stop_signal;
  }
  print_summary(std::cout, "done", s, directory);
  return 0;
}

int check_command(const std::string& deck, const std::vector<std::string>& sets) {
  const Problem problem = load_deck(deck, sets);
  HistoryColumns(problem.materials, problem.particles, problem.run.inflow, problem.domain);  // names fit a CSV
  std::map<int, std::size_t> per_material;
  for (int m : problem.particles.material) ++per_material[m];
  std::cout << fmt::format("{}: valid, {} particles\n", deck, problem.particles.size());
  for (const auto& [m, count] : per_material)
    std::cout << fmt::format("  material '{}' ({}): {} particles\n", problem.materials[m].name,
                             problem.materials[m].eos->name(), count);
  // The first mesh says whether each material holds the mass its regions give it; past a
  // million particles that takes longer than a check should, and the run says it at its start.
  if (problem.particles.size() <= kCheckMeshLimit) {
    for (const std::string& warning : setup_warnings(problem))
      std::cout << "  warning: " << warning << '\n';
  } else {
    std::cout << fmt::format("  (the materials' first masses are not checked above {} "
                             "particles: tessera run reports them at its start)\n",
                             kCheckMeshLimit);
  }
  // Each probe's particle, how far from the asked point, and any other as near (a probe
  // between particle rows follows the lowest-numbered of them).
  const Particles& p = problem.particles;
  for (const ProbeSpec& probe : problem.output.probes) {
    const std::size_t i = nearest_material_particle(p, probe.x, probe.y);
    const double distance = std::hypot(p.x[i] - probe.x, p.y[i] - probe.y);
    std::cout << fmt::format("  probe '{}' at ({:.6g}, {:.6g}) m follows particle id {} (material "
                             "'{}') at ({:.6g}, {:.6g}) m, {:.3g} m away\n",
                             probe.name, probe.x, probe.y, p.id[i], problem.materials[p.material[i]].name,
                             p.x[i], p.y[i], distance);
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i || p.is_void[j]) continue;
      const double other = std::hypot(p.x[j] - probe.x, p.y[j] - probe.y);
      if (std::abs(other - distance) <= 1e-9 * std::max(distance, 1e-300))
        std::cout << fmt::format("    as near: particle id {} at ({:.6g}, {:.6g}) m (the probe sits "
                                 "between particles; it took the lowest id)\n",
                                 p.id[j], p.x[j], p.y[j]);
    }
  }
  return 0;
}

// The materials library (setup/data_directory.hpp says where it is found) with each
// entry's reference density, EOS, sound speed c0, shear modulus G and yield stress Y.
int materials_command() {
  const MaterialLibrary library = load_material_library(material_library_path());
  std::cout << fmt::format("materials library {}\n{:<28} {:<14} {:>12} {:>10} {:>10} {:>10}\n",
                           library.path.string(), "name", "eos", "rho [kg/m3]", "c0 [m/s]",
                           "G [GPa]", "Y [GPa]");
  for (const LibraryMaterialSummary& m : summarize_material_library(library))
    std::cout << fmt::format("{:<28} {:<14} {:>12.6g} {:>10.0f} {:>10.4g} {:>10.4g}\n  source: {}\n",
                             m.name, m.eos, m.reference_density, m.sound_speed,
                             1e-9 * m.shear_modulus, 1e-9 * m.yield_stress, m.source);
  return 0;
}

int export_command(const std::string& snapshot, const std::string& csv) {
  const SnapshotData data = read_snapshot(snapshot);
  export_particles_csv(data, csv);
  std::cout << fmt::format("wrote {} particles at t = {:.6g} s to {}\n", data.particles.size(),
                           data.time, csv);
  return 0;
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer (TESSERA_SANITIZE): fontconfig, through Cairo's text, keeps its caches
// until exit by design; that is not a leak of ours.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

int main(int argc, char** argv) {
  CLI::App app{"Tessera: free-Lagrange hydrocode for elastic-plastic solids (Howell & Ball 2002)"};
  app.set_version_flag("--version", "tessera " TESSERA_VERSION);
  app.require_subcommand(1);

  std::string deck, output, snapshot, csv;
  std::vector<std::string> sets;
  auto* run = app.add_subcommand("run", "run a deck");
  run->add_option("deck", deck, "the TOML deck")->required();
  run->add_option("-o,--output", output, "output directory (default out/<deck name>)");
  run->add_option("--set", sets, "override a deck key, e.g. --set run.cfl=0.3")->take_all();
  RunOptions run_options;
  std::string restart;
  run->add_option("--restart", restart, "continue from this checkpoint (checkpoint.h5)");
  run->add_flag("-q,--quiet", run_options.quiet, "no progress reports on stderr");

  auto* check = app.add_subcommand("check", "validate a deck without running it");
  check->add_option("deck", deck, "the TOML deck")->required();
  check->add_option("--set", sets, "override a deck key")->take_all();

  auto* exp = app.add_subcommand("export", "write a snapshot's particles as CSV");
  exp->add_option("snapshot", snapshot, "a snapshot_NNNNN.h5 file")->required();
  exp->add_option("--csv", csv, "the CSV file to write")->required();

  std::string field, png;
  RenderOptions picture;
  auto* render = app.add_subcommand(
      "render", "draw one field of a snapshot as a PNG; of a run directory, every snapshot (frames)");
  render->add_option("snapshot", snapshot,
                     "a snapshot_NNNNN.h5 file, or a run's directory (all its snapshots, or with "
                     "--time the one nearest it)")
      ->required();
  render->add_option("--field", field, "the field to colour by, e.g. density")->required();
  render->add_option("-o,--output", png,
                     "the PNG file to write (the frames' directory for a whole run)")
      ->required();
  double render_time = std::numeric_limits<double>::quiet_NaN();
  render->add_option("--time", render_time, "with a run directory: the snapshot nearest this time [s]");
  render->add_flag("--mesh", picture.draw_mesh, "draw every cell edge");
  render->add_option("--contours", picture.contour_interval, "contour lines at this interval")
      ->check(CLI::PositiveNumber);
  render->add_flag("--log", picture.log_scale, "colour (and contour) by log10 of the field");
  render->add_option("--width", picture.map_width_pixels, "the map's width in pixels")
      ->check(CLI::Range(16, 8000));
  std::vector<double> colour_range;
  render->add_option("--range", colour_range, "the colour bar's ends LOW HIGH (default: the field's)")
      ->expected(2);
  std::vector<double> window;
  render->add_option("--window", window, "draw only x0,x1,y0,y1 [m] of the domain")
      ->expected(4)
      ->delimiter(',');

  auto* materials = app.add_subcommand("materials", "list the materials library");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : kExitInput;
  }
  try {
    if (*run) {
      if (!restart.empty()) run_options.restart = restart;
      return run_command(deck, output, sets, run_options);
    }
    if (*check) return check_command(deck, sets);
    if (*materials) return materials_command();
    if (*render) {
      if (colour_range.size() == 2) {
        picture.range_low = colour_range[0];
        picture.range_high = colour_range[1];
      }
      std::optional<Domain> area;
      if (window.size() == 4) area = Domain{window[0], window[1], window[2], window[3]};
      const bool run_directory = std::filesystem::is_directory(snapshot);
      if (!run_directory && !std::isnan(render_time))
        throw InputError(fmt::format("--time picks among a run's snapshots: give the run's "
                                     "directory, not the snapshot file '{}'",
                                     snapshot));
      if (run_directory && std::isnan(render_time)) {
        const std::size_t frames = render_run_sequence(snapshot, field, png, picture, area);
        std::cout << fmt::format("wrote {} frames in {}\n", frames, png);
        return 0;
      }
      const std::string chosen = run_directory ? snapshot_nearest(snapshot, render_time).string() : snapshot;
      render_snapshot_png(chosen, field, png, picture, area);
      std::cout << fmt::format("wrote {}{}\n", png, run_directory ? " from " + chosen : "");
      return 0;
    }
    return export_command(snapshot, csv);
  } catch (const InputError& e) {
    std::cerr << "tessera: error: " << e.what() << "\n";
    return kExitInput;
  } catch (const PhysicsError& e) {
    std::cerr << "tessera: the simulation went non-physical: " << e.what() << "\n";
    return kExitPhysics;
  } catch (const std::bad_alloc&) {
    std::cerr << "tessera: error: out of memory: the problem needs more memory than this machine "
                 "gives it (coarsen the regions' spacing, or run on a larger machine)\n";
    return kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "tessera: unexpected failure: " << e.what() << "\n";
    return kExitFailure;
  }
}
