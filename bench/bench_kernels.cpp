// Kernel benchmarks, 76,800 particles (the paper's Table VI size): the mesh rebuild per
// particle next to a bare CGAL Delaunay insertion of the same points, the hydro and the
// deviatoric operators per particle-step, particle-steps per second of the Sod deck, the
// low-velocity impact's step phase by phase, and whole runs: the Sod problem of the comparison
// with RICH and the low-velocity impact to 3 us (these take a minute or two), and the
// machine's own scaling from one thread to two.
#include <benchmark/benchmark.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <omp.h>

#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tessera/eos/ideal_gas.hpp"
#include "tessera/eos/stiffened_gas.hpp"
#include "tessera/solver/deviatoric_operator.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/riemann/riemann_solver.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/solver/hydro_operator.hpp"
#include "tessera/solver/simulation.hpp"
#include "tessera/solver/thermodynamics.hpp"

namespace {

using namespace tessera;

constexpr int kNx = 240, kNy = 320;  // 76,800 particles, the paper's Table VI size
const Domain kBox{0.0, 0.030, 0.0, 0.040};

Particles jittered_lattice() {
  Particles p;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> shake(-0.25, 0.25);
  const double h = kBox.width() / kNx;
  for (int j = 0; j < kNy; ++j)
    for (int i = 0; i < kNx; ++i)
      p.add((i + 0.5 + shake(rng)) * h, (j + 0.5 + shake(rng)) * h, 0, 0, h * h, 1.0,
            2.5 * (1.0 + 0.1 * std::sin(40.0 * i * h)), 0, false);
  return p;
}

// items_per_second = particles (or particle-steps) per second; 1e9 / it is ns per particle.
void per_particle(benchmark::State& state, std::size_t n) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void BM_BareCgalInsertion(benchmark::State& state) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const Particles p = jittered_lattice();
  std::vector<K::Point_2> points;
  for (std::size_t i = 0; i < p.size(); ++i) points.emplace_back(p.x[i], p.y[i]);
  for (auto _ : state) {
    CGAL::Delaunay_triangulation_2<K> dt(points.begin(), points.end());
    benchmark::DoNotOptimize(dt.number_of_faces());
  }
  per_particle(state, p.size());
}
BENCHMARK(BM_BareCgalInsertion)->Unit(benchmark::kMillisecond);

// Arg 0: each rebuild of new particles (fresh triangulations); Arg 1: of the same particles
// moved back and forth by up to 5 % of the spacing, as between two rebuilds of a run (the
// triangulation repaired by flips). Both warm: the builder's arrays have their size.
void BM_MeshRebuild(benchmark::State& state) {
  const bool same_particles = state.range(0) == 1;
  const Particles p = jittered_lattice();
  Particles other = p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> nudge(-0.05, 0.05);
  const double h = kBox.width() / kNx;
  for (std::size_t i = 0; i < other.size(); ++i) {
    other.x[i] += nudge(rng) * h;
    other.y[i] += nudge(rng) * h;
    if (!same_particles) other.id[i] += static_cast<long>(p.size());
  }
  Mesh mesh;
  PointPositions points;
  VoronoiMeshBuilder builder;
  builder.build(p, kBox, mesh, points);
  bool odd = false;
  long repaired = 0;
  for (auto _ : state) {
    odd = !odd;
    builder.build(odd ? other : p, kBox, mesh, points);
    repaired += builder.last_build_repaired() ? 1 : 0;
    benchmark::DoNotOptimize(mesh.cell_area.data());
  }
  per_particle(state, p.size());
  state.counters["repaired_share"] = static_cast<double>(repaired) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_MeshRebuild)->Arg(0)->Arg(1)->ArgName("same_particles")->Unit(benchmark::kMillisecond);

void BM_HydroOperator(benchmark::State& state) {
  auto eos = std::make_shared<IdealGas>(1.4);
  const MaterialTable materials{fluid_material("gas", eos)};
  Particles p = jittered_lattice();
  update_equation_of_state(p, materials);
  Mesh mesh;
  PointPositions points;
  build_voronoi_mesh(p, kBox, mesh, points);
  HydroOperator hydro(make_riemann_solver("dukowicz"),
                      state.range(0) ? Reconstruction::muscl : Reconstruction::first_order);
  CellCoupling coupling;
  coupling.prepare(mesh, points, p, false, true);
  const Particles initial = p;
  for (auto _ : state) {
    hydro.apply(1e-9, mesh, points, coupling, PlanarCoordinates(), materials, p);
    state.PauseTiming();
    p = initial;
    state.ResumeTiming();
  }
  per_particle(state, p.size());
}
BENCHMARK(BM_HydroOperator)->Arg(0)->Arg(1)->ArgName("muscl")->Unit(benchmark::kMillisecond);

void BM_DeviatoricOperator(benchmark::State& state) {
  // Aluminium of Table I with strength, on the same jittered lattice, a velocity field with
  // shear so every stage does real work.
  Material aluminium;
  aluminium.name = "aluminium";
  aluminium.eos = std::make_shared<StiffenedGas>(2785, 5328, 2.0, 1.338, -1e300);
  aluminium.hugoniot_slope = 1.338;
  aluminium.strength = std::make_shared<ElasticPerfectlyPlastic>(2.76e10, 3.0e8);
  const MaterialTable materials{aluminium};
  Particles p = jittered_lattice();
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.density[i] = 2785.0;
    p.mass[i] *= 2785.0;
    p.u[i] = 100.0 * std::sin(200.0 * p.y[i]);
  }
  update_equation_of_state(p, materials);
  Mesh mesh;
  PointPositions points;
  build_voronoi_mesh(p, kBox, mesh, points);
  CellCoupling coupling;
  coupling.prepare(mesh, points, p, false, true);
  const std::vector<double> face_velocity(mesh.n_faces(), 0.0);
  const std::vector<std::uint8_t> no_parting(mesh.n_faces(), 0);
  DeviatoricOperator deviatoric;
  const Particles initial = p;
  for (auto _ : state) {
    deviatoric.apply(1e-9, mesh, points, coupling, PlanarCoordinates(), materials, face_velocity, no_parting, p);
    state.PauseTiming();
    p = initial;
    state.ResumeTiming();
  }
  per_particle(state, p.size());
}
BENCHMARK(BM_DeviatoricOperator)->Unit(benchmark::kMillisecond);

void BM_SodDeckSteps(benchmark::State& state) {
  const Problem problem =
      load_deck(TESSERA_SOURCE_DIR "/examples/sod.toml",
                {"region[0].spacing=0.00125", "region[1].spacing=0.00125", "domain.y_max=0.0125"});
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  for (auto _ : state) sim.step(1e30);
  state.counters["particles"] = static_cast<double>(problem.particles.size());
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * problem.particles.size()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SodDeckSteps)->Unit(benchmark::kMillisecond)->Iterations(20);

// The paper's low-velocity impact (examples/lv_impact.toml) at Table VI's 19,200 (Arg 120,
// N_recon 3) or 76,800 particles (Arg 240, N_recon 8), 60 steps from the start: particle-steps
// per second and each phase's share of the step (solver/step_timings.hpp) as counters, in
// milliseconds per step, on the paper's Voronoi mesh (as issue 10 measured it). OMP_NUM_THREADS
// sets the threads.
// examples/lv_impact.toml with nx particles across (spacing 30 mm / nx) and Table VI's N_recon;
// its power-diagram mesh (cell volumes following m/rho) unless `voronoi`, the paper's mesh.
Problem lv_impact_problem(int nx, bool voronoi = false) {
  const double h = 0.030 / nx;
  std::vector<std::string> overrides = {fmt::format("run.mesh_rebuild_every={}", nx >= 240 ? 8 : 3)};
  if (voronoi) overrides.push_back("mesh.cell_volumes_follow_density=false");
  for (int r = 0; r < 3; ++r) overrides.push_back(fmt::format("region[{}].spacing={}", r, h));
  return load_deck(TESSERA_SOURCE_DIR "/examples/lv_impact.toml", overrides);
}

// Each phase's share of the step (solver/step_timings.hpp) as counters, in milliseconds per step,
// and the meshes built, of them afresh.
void phase_counters(benchmark::State& state, const StepTimings& phases, long steps) {
  const double per_step = 1e3 / static_cast<double>(steps);
  state.counters["ms_timestep"] = per_step * phases.timestep;
  state.counters["ms_coupling"] = per_step * phases.coupling;
  state.counters["ms_hydro"] = per_step * phases.hydro;
  state.counters["ms_deviatoric"] = per_step * phases.deviatoric;
  state.counters["ms_eos"] = per_step * phases.thermodynamics;
  state.counters["ms_motion"] = per_step * phases.motion;
  state.counters["ms_boundaries"] = per_step * phases.boundaries;
  state.counters["ms_mesh_motion"] = per_step * phases.mesh_motion;
  state.counters["ms_mesh_rebuild"] = per_step * phases.mesh_rebuild;
  state.counters["ms_hydro_reconstruction"] = per_step * phases.hydro_parts.reconstruction;
  state.counters["ms_hydro_riemann"] = per_step * phases.hydro_parts.riemann;
  state.counters["ms_hydro_update"] = per_step * phases.hydro_parts.update;
  state.counters["ms_deviatoric_gradients"] = per_step * phases.deviatoric_parts.gradients;
  state.counters["ms_deviatoric_predictor"] = per_step * phases.deviatoric_parts.predictor;
  state.counters["ms_deviatoric_flux"] = per_step * phases.deviatoric_parts.flux;
  state.counters["ms_deviatoric_corrector"] = per_step * phases.deviatoric_parts.corrector;
  state.counters["mesh_builds"] = static_cast<double>(phases.mesh_builds);
  state.counters["fresh_builds"] = static_cast<double>(phases.fresh_triangulations);
}

void BM_LowVelocityImpactPhases(benchmark::State& state) {
  const Problem problem = lv_impact_problem(static_cast<int>(state.range(0)), true);
  constexpr int kSteps = 60;
  StepTimings phases;
  long particle_steps = 0;
  for (auto _ : state) {
    Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
    for (int k = 0; k < kSteps; ++k) sim.step(1e30);
    phases = sim.timings();
    particle_steps += static_cast<long>(kSteps * sim.particles().size());
  }
  state.counters["particles"] = static_cast<double>(problem.particles.size());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(particle_steps), benchmark::Counter::kIsRate);
  phase_counters(state, phases, kSteps);  // of the (last) run
}
BENCHMARK(BM_LowVelocityImpactPhases)->Arg(120)->Arg(240)->Unit(benchmark::kSecond)->Iterations(1);

// How each phase scales from one thread to two (issue: every phase at least 1.8x), measured
// so that the machine's load, which drifts by tens of percent over a minute, falls on both
// alike: one simulation of the 76,800-particle impact alternates blocks of 8 steps (one
// rebuild each, N_recon 8) on one thread and on two (its results do not depend on the thread
// count), 16 blocks of each after 16 steps of warm-up. Counters: speedup_<phase> = its time on
// one thread over its time on two, and speedup_step for the whole step.
// The step's phases (solver/step_timings.hpp) by the names the counters give them; the
// outflow and inflow phase is left out (the impact has neither: it takes microseconds).
struct NamedPhase {
  const char* name;
  double StepTimings::*time;
};
constexpr NamedPhase kPhases[] = {
    {"timestep", &StepTimings::timestep}, {"coupling", &StepTimings::coupling},
    {"hydro", &StepTimings::hydro},       {"deviatoric", &StepTimings::deviatoric},
    {"eos", &StepTimings::thermodynamics}, {"motion", &StepTimings::motion},
    {"mesh_motion", &StepTimings::mesh_motion},
    {"mesh_rebuild", &StepTimings::mesh_rebuild}};

void BM_PhaseScaling(benchmark::State& state) {
  const Problem problem = lv_impact_problem(240, true);
  constexpr int kBlock = 8, kBlocks = 16, kWarmUp = 16;
  const int most_threads = omp_get_max_threads();
  StepTimings per_threads[2];  // the phases' time on one thread, on two
  for (auto _ : state) {
    Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
    for (int k = 0; k < kWarmUp; ++k) sim.step(1e30);
    for (int block = 0; block < 2 * kBlocks; ++block) {
      const int slot = block % 2;
      omp_set_num_threads(slot + 1);
      const StepTimings before = sim.timings();
      for (int k = 0; k < kBlock; ++k) sim.step(1e30);
      for (const NamedPhase& phase : kPhases)
        per_threads[slot].*phase.time += sim.timings().*phase.time - before.*phase.time;
    }
  }
  omp_set_num_threads(most_threads);
  const StepTimings &one = per_threads[0], &two = per_threads[1];
  state.counters["speedup_step"] = one.total() / two.total();
  for (const NamedPhase& phase : kPhases)
    state.counters[std::string("speedup_") + phase.name] = one.*phase.time / two.*phase.time;
}
BENCHMARK(BM_PhaseScaling)->Unit(benchmark::kSecond)->Iterations(1);

// The machine's own ceiling for BM_PhaseScaling, measured the same way (alternating blocks on
// one thread and on two): a loop that streams three arrays of 16 M doubles from memory (a
// triad, a = b + s c) and one that computes in registers. A phase that streams its arrays
// cannot scale better than the first (on this project's machine about 1.5x, against 2.0x for
// the second). Counters: speedup_stream, speedup_compute, and the stream's GB/s on two threads.
void BM_MachineScaling(benchmark::State& state) {
  constexpr long kStream = 1L << 24;
  constexpr int kBlocks = 8;
  std::vector<double> a(kStream, 0.0), b(kStream, 1.0), c(kStream, 2.0);
  const int most_threads = omp_get_max_threads();
  double stream_time[2] = {0.0, 0.0}, compute_time[2] = {0.0, 0.0}, sink = 0.0;
  for (auto _ : state) {
    for (int block = 0; block < 2 * kBlocks; ++block) {
      const int slot = block % 2;
      omp_set_num_threads(slot + 1);
      double start = omp_get_wtime();
#pragma omp parallel for schedule(static)
      for (long i = 0; i < kStream; ++i) a[i] = b[i] + 1.5 * c[i];
      stream_time[slot] += omp_get_wtime() - start;
      start = omp_get_wtime();
      double total = 0.0;
#pragma omp parallel reduction(+ : total)
      {
        // The same work per thread on either count: the rate doubles if the cores do.
        double x = 1.0 + omp_get_thread_num();
        const long iterations = 20000000L / omp_get_num_threads();
        for (long i = 0; i < iterations; ++i) x = x * 1.0000001 + 1e-9;
        total += x;
      }
      compute_time[slot] += omp_get_wtime() - start;
      sink += total + a[kStream / 2];
    }
  }
  benchmark::DoNotOptimize(sink);
  omp_set_num_threads(most_threads);
  state.counters["speedup_stream"] = stream_time[0] / stream_time[1];
  state.counters["speedup_compute"] = compute_time[0] / compute_time[1];
  state.counters["stream_GB_per_s_two_threads"] =
      3.0 * 8.0 * static_cast<double>(kStream) * kBlocks * static_cast<double>(state.iterations()) /
      stream_time[1] / 1e9;
}
BENCHMARK(BM_MachineScaling)->Unit(benchmark::kMillisecond)->Iterations(1);

// Steps a simulation to the end time of its deck; returns the particle-steps taken.
long run_to_end(Simulation& sim, double end_time) {
  long particle_steps = 0;
  while (sim.time() < end_time) {
    particle_steps += static_cast<long>(sim.particles().size());
    sim.step(end_time - sim.time());
  }
  return particle_steps;
}

// Runs the problem to its end time: its rate (particle-steps per second) as counter `rate`, the
// steps, the mesh rebuilds and each phase's milliseconds per step (of the last run).
void run_whole(benchmark::State& state, const Problem& problem, const char* rate) {
  long particle_steps = 0, steps = 0, rebuilds = 0;
  StepTimings phases;
  for (auto _ : state) {
    Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
    particle_steps += run_to_end(sim, problem.run.end_time);
    steps = sim.step_count();
    rebuilds = sim.rebuild_count();
    phases = sim.timings();
  }
  state.counters["particles"] = static_cast<double>(problem.particles.size());
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["rebuilds"] = static_cast<double>(rebuilds);
  state.counters[rate] = benchmark::Counter(static_cast<double>(particle_steps), benchmark::Counter::kIsRate);
  phase_counters(state, phases, steps);
}

// The Sod problem of the comparison with RICH (bench/sod_square.toml: second order, the mesh
// rebuilt every step) to t = 0.225 at 100 x 100 (Arg 100) or 200 x 200 particles (Arg 200):
// cell-updates per second (RICH: 0.15 M per core at 100 x 100).
void BM_SodSquareWhole(benchmark::State& state) {
  const double h = 1.0 / static_cast<double>(state.range(0));
  run_whole(state, load_deck(TESSERA_SOURCE_DIR "/bench/sod_square.toml",
                             {fmt::format("region[0].spacing={}", h), fmt::format("region[1].spacing={}", h)}),
            "cell_updates_per_s");
}
BENCHMARK(BM_SodSquareWhole)->Arg(100)->Arg(200)->Unit(benchmark::kSecond)->Iterations(1);

// The whole low-velocity impact to 3 us (section 4.3) at 19,200 (Arg 120, N_recon 3) or 76,800
// particles (Arg 240, N_recon 8), as BM_LowVelocityImpactPhases but every step of it (no
// outputs): wall time and particle-steps per second; voronoi:1 on the paper's Voronoi mesh,
// voronoi:0 on the deck's power diagram.
void BM_LowVelocityImpactWhole(benchmark::State& state) {
  run_whole(state, lv_impact_problem(static_cast<int>(state.range(0)), state.range(1) != 0),
            "particle_steps_per_s");
}
BENCHMARK(BM_LowVelocityImpactWhole)
    ->ArgNames({"nx", "voronoi"})
    ->ArgsProduct({{120, 240}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
