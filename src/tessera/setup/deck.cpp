#include "tessera/setup/deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <climits>
#include <cstring>
#include <fstream>
#include <sstream>

#include "tessera/core/error.hpp"
#include "tessera/riemann/riemann_solver.hpp"
#include "tessera/setup/deck_overrides.hpp"
#include "tessera/setup/deck_reader.hpp"
#include "tessera/setup/inflow_from_deck.hpp"
#include "tessera/setup/materials_from_deck.hpp"
#include "tessera/setup/probes_from_deck.hpp"
#include "tessera/setup/regions_from_deck.hpp"
#include "tessera/solver/thermodynamics.hpp"

namespace tessera {

namespace {

constexpr std::array<std::string_view, 2> kInterfaces = {"welded", "frictionless"};
constexpr std::array<std::string_view, 2> kReconstructions = {"muscl", "first_order"};
constexpr std::array<std::string_view, 2> kVoidMotions = {"kinematic", "paper"};
constexpr std::array<std::string_view, 3> kBoundaryKinds = {"wall", "outflow", "periodic"};
// The default run.dt_min as a fraction of run.end_time: a run that would need 10^12 steps has
// stalled.
constexpr double kDefaultDtMinFraction = 1e-12;

toml::table parse_deck_file(const std::filesystem::path& deck) {
  std::error_code ignored;
  if (std::filesystem::is_directory(deck, ignored))
    throw InputError(fmt::format("{}: is a directory, not a deck file", deck.string()));
  std::ifstream in(deck, std::ios::binary);
  if (!in)
    throw InputError(
        fmt::format("{}: cannot open the deck file: {}", deck.string(), std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return toml::parse(text.str(), deck.string());
  } catch (const toml::parse_error& error) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", deck.string(),
                                 error.source().begin.line, error.source().begin.column,
                                 error.description()));
  }
}

RunControl read_run(TableReader run) {
  RunControl control;
  control.end_time = run.require_number("end_time", Range::greater_than(0));
  control.cfl = run.get_number("cfl", control.cfl, Range::left_open(0, 1));
  control.mesh_rebuild_every = static_cast<int>(
      run.get_integer("mesh_rebuild_every", control.mesh_rebuild_every, 1, INT_MAX));
  control.reconstruction =
      run.get_string_choice("reconstruction", "muscl", kReconstructions) == "first_order"
          ? Reconstruction::first_order
          : Reconstruction::muscl;
  {
    const std::vector<std::string> solvers = riemann_solver_names();
    const std::vector<std::string_view> allowed(solvers.begin(), solvers.end());
    control.riemann_solver = run.get_string_choice("riemann_solver", control.riemann_solver, allowed);
  }
  control.max_steps = run.get_integer("max_steps", control.max_steps, 1, LONG_MAX);
  control.dt_max_growth =
      run.get_number("dt_max_growth", control.dt_max_growth, Range::closed(1, 10));
  control.dt_initial = run.get_number("dt_initial", control.dt_initial, Range::at_least(0));
  control.dt_min = run.get_number("dt_min", kDefaultDtMinFraction * control.end_time,
                                  Range::at_least(0));
  control.dt_collapse = run.get_number("dt_collapse", control.dt_collapse, Range::left_open(0, 1));
  control.frictionless_interfaces =
      run.get_string_choice("material_interfaces", "welded", kInterfaces) == "frictionless";
  run.reject_unknown_keys();
  return control;
}

// [domain.boundaries]: what each side is (docs/method.md, "Boundaries"); walls by default.
void read_boundaries(TableReader table, Domain& domain) {
  for (const Side side : kSides) {
    const std::string kind = table.get_string_choice(side_name(side), "wall", kBoundaryKinds);
    domain.boundary[static_cast<int>(side)] = kind == "outflow"    ? BoundaryKind::outflow
                                              : kind == "periodic" ? BoundaryKind::periodic
                                                                   : BoundaryKind::wall;
  }
  for (const auto& [low, high] : {std::pair{Side::x_min, Side::x_max}, std::pair{Side::y_min, Side::y_max}}) {
    if ((domain.kind(low) == BoundaryKind::periodic) == (domain.kind(high) == BoundaryKind::periodic))
      continue;
    const Side periodic = domain.kind(low) == BoundaryKind::periodic ? low : high;
    const Side other = periodic == low ? high : low;
    table.fail(side_name(periodic),
               fmt::format("a periodic boundary joins both sides of an axis: make {} \"periodic\" "
                           "too, or {} a \"wall\" or an \"outflow\"",
                           side_name(other), side_name(periodic)));
  }
  table.reject_unknown_keys();
}

Domain read_domain(TableReader domain) {
  const Vec2 x = domain.require_interval("x_min", "x_max");
  const Vec2 y = domain.require_interval("y_min", "y_max");
  if (domain.has("walls"))
    domain.fail("walls", "is replaced by the table [domain.boundaries], with keys x_min, x_max, "
                         "y_min and y_max, each \"wall\" (the default), \"outflow\" or "
                         "\"periodic\": remove the key");
  Domain result{x[0], x[1], y[0], y[1]};
  if (auto boundaries = domain.get_table("boundaries")) read_boundaries(*boundaries, result);
  domain.reject_unknown_keys();
  return result;
}

// [void]: control of the volumetric error at free surfaces, eq. (48).
VoidControl read_void(TableReader table) {
  VoidControl control;
  control.motion = table.get_string_choice("motion", "kinematic", kVoidMotions) == "paper"
                       ? VoidMotion::paper
                       : VoidMotion::kinematic;
  if (control.motion == VoidMotion::paper) {
    control.gain = table.get_number("volume_error_gain", control.gain, Range::at_least(0));
    control.flow_time = table.require_number("flow_time", Range::greater_than(0));
  } else {
    // The kinematic void corrects the volumetric error itself, each step (void_motion.hpp).
    for (const std::string_view key : {"volume_error_gain", "flow_time"})
      if (table.has(key))
        table.fail(key, "applies to [void] motion = \"paper\" only: the kinematic void (the "
                        "default) corrects the surface cells' volumetric error itself every "
                        "step; remove the key, or set motion = \"paper\"");
  }
  control.remove_fraction =
      table.get_number("remove_fraction", control.remove_fraction, Range::closed(0, 0.5));
  control.split_ratio = table.get_number("split_ratio", control.split_ratio, Range::at_least(2));
  control.fill_above = table.get_number("fill_above", control.fill_above, Range::at_least(0));
  control.open_cracks = table.get_bool("open_cracks", control.open_cracks);
  table.reject_unknown_keys();
  return control;
}

// [mesh]: the power weights that keep the material cells' areas on m / rho
// (solver/volume_matching.hpp).
VolumeMatchingControl read_mesh(TableReader table) {
  VolumeMatchingControl control;
  control.enabled = table.get_bool("cell_volumes_follow_density", control.enabled);
  control.face_margin =
      table.get_number("face_margin", control.face_margin, Range::closed(0.01, 0.4));
  control.rebuild_above =
      table.get_number("rebuild_above", control.rebuild_above, Range::at_least(0));
  control.merge_closer_than =
      table.get_number("merge_closer_than", control.merge_closer_than, Range::closed(0, 0.5));
  table.reject_unknown_keys();
  return control;
}

// A rolling checkpoint by default every ten minutes of wall time, each replacing the last, so
// that a failed or killed run has a recent state to continue from, at no cost to a short run
// (ten per run by simulated time wrote 330 MB into the 25 s impact at 76,800 particles).
constexpr double kDefaultCheckpointWallInterval = 600.0;  // [s]

OutputControl read_output(TableReader output) {
  OutputControl control;
  control.history_interval = output.get_number("history_interval", 0.0, Range::at_least(0));
  control.snapshot_interval = output.get_number("snapshot_interval", 0.0, Range::at_least(0));
  control.checkpoint_interval = output.get_number("checkpoint_interval", 0.0, Range::at_least(0));
  control.checkpoint_wall_interval = output.get_number(
      "checkpoint_wall_interval", kDefaultCheckpointWallInterval, Range::at_least(0));
  output.reject_unknown_keys();
  return control;
}

}  // namespace

Problem load_deck(const std::filesystem::path& deck, const std::vector<std::string>& overrides) {
  auto source = std::make_shared<DeckSource>();
  source->path = deck.string();
  toml::table document = parse_deck_file(deck);
  source->overrides = apply_overrides(document, overrides, source->path);

  TableReader root(document, "", source);
  Problem problem;
  problem.name = deck.stem().string();
  problem.run = read_run(root.require_table("run"));
  problem.domain = read_domain(root.require_table("domain"));
  problem.materials = read_materials(root);
  problem.specified_mass =
      add_region_particles(root, problem.materials, problem.domain, problem.particles);
  problem.run.inflow = read_inflows(root, problem.materials, problem.domain);
  // [void] is optional: the kinematic void needs no settings (docs/decks.md).
  if (auto void_table = root.get_table("void")) problem.run.void_control = read_void(*void_table);
  if (auto mesh = root.get_table("mesh")) problem.run.volume_matching = read_mesh(*mesh);
  if (auto output = root.get_table("output"))
    problem.output = read_output(*output);
  else
    problem.output.checkpoint_wall_interval = kDefaultCheckpointWallInterval;
  problem.output.probes = read_probes(root, document, source, problem.domain);
  root.reject_unknown_keys();

  update_equation_of_state(problem.particles, problem.materials);
  return problem;
}

}  // namespace tessera
