#pragma once
// probes.csv: the histories of Lagrangian probes (deck [[probe]]). Each probe follows one
// particle, the non-void particle nearest its position at t = 0, and every row records, for
// one probe at one time, that particle's position and the fields any probe asked for:
//   time,probe,x,y,<field>,...
// A probe knows its particle by id, so it keeps it when others come and go; once its particle
// has left through an outflow side the probe writes no more rows. The field columns are the
// union of the probes' fields in the order they are first asked for; a probe leaves the fields
// it did not ask for empty.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/diagnostics/particle_fields.hpp"
#include "tessera/problem/output_control.hpp"

namespace tessera {

// The index of the non-void particle nearest (x, y); the lowest index among equals.
// Throws InputError when there is no non-void particle.
std::size_t nearest_material_particle(const Particles& particles, double x, double y);

class ProbeRecorder {
 public:
  // Chooses each probe's particle from `initial` and, when there is any probe, creates
  // (truncates) the file and writes its header. Throws InputError if it cannot. Field names
  // must be those of particle_fields() (the deck reader checks them).
  // With resume_bytes, continues a restarted run's file instead: keeps its first
  // resume_bytes and appends.
  ProbeRecorder(const std::filesystem::path& path, std::vector<ProbeSpec> probes,
                const Particles& initial, std::optional<std::uintmax_t> resume_bytes = {});
  ~ProbeRecorder();
  ProbeRecorder(const ProbeRecorder&) = delete;
  ProbeRecorder& operator=(const ProbeRecorder&) = delete;

  // One row per probe at full precision (%.17g), flushed; nothing when there is no probe.
  void write(double time, const Particles& particles);

  // Bytes written to the file so far (0 without probes), for a checkpoint.
  std::uintmax_t bytes() const;

 private:
  void write_line(const std::string& line);

  std::filesystem::path path_;
  std::vector<ProbeSpec> probes_;
  // The id of the particle each probe follows (core/particles.hpp): void particles come and
  // go (solver/void_population.hpp) and material ones may leave through an outflow.
  std::vector<long> particle_id_;
  std::vector<ParticleField> columns_;
  std::vector<std::vector<bool>> records_column_;  // [probe][column]
  std::FILE* file_ = nullptr;
};

}  // namespace tessera
