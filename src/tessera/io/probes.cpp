#include "tessera/io/probes.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/io/resumed_file.hpp"

namespace tessera {

std::size_t nearest_material_particle(const Particles& particles, double x, double y) {
  std::size_t nearest = particles.size();
  double nearest_distance_squared = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.is_void[i]) continue;
    const double dx = particles.x[i] - x, dy = particles.y[i] - y;
    if (dx * dx + dy * dy < nearest_distance_squared) {
      nearest = i;
      nearest_distance_squared = dx * dx + dy * dy;
    }
  }
  if (nearest == particles.size())
    throw InputError(fmt::format("no material particle for a probe at ({}, {}) to follow", x, y));
  return nearest;
}

ProbeRecorder::ProbeRecorder(const std::filesystem::path& path, std::vector<ProbeSpec> probes,
                             const Particles& initial,
                             std::optional<std::uintmax_t> resume_bytes)
    : path_(path), probes_(std::move(probes)) {
  if (probes_.empty()) return;
  for (const ProbeSpec& probe : probes_) {
    particle_id_.push_back(initial.id[nearest_material_particle(initial, probe.x, probe.y)]);
    for (const std::string& name : probe.fields) {
      const auto field = find_particle_field(name);
      assert(field);
      const auto same_name = [&](const ParticleField& f) { return f.name == name; };
      if (std::none_of(columns_.begin(), columns_.end(), same_name)) columns_.push_back(*field);
    }
  }
  for (const ProbeSpec& probe : probes_) {
    std::vector<bool> records;
    for (const ParticleField& column : columns_)
      records.push_back(std::find(probe.fields.begin(), probe.fields.end(), column.name) !=
                        probe.fields.end());
    records_column_.push_back(std::move(records));
  }

  if (resume_bytes) {
    file_ = reopen_for_appending(path_, *resume_bytes, "probe file");
    return;
  }
  file_ = std::fopen(path_.c_str(), "w");
  if (file_ == nullptr)
    throw InputError(fmt::format("cannot create probe file '{}'", path_.string()));
  std::string header = "time,probe,x,y";
  for (const ParticleField& column : columns_) header += fmt::format(",{}", column.name);
  write_line(header);
}

ProbeRecorder::~ProbeRecorder() {
  if (file_ != nullptr) std::fclose(file_);
}

std::uintmax_t ProbeRecorder::bytes() const {
  return file_ == nullptr ? 0 : bytes_written(file_);
}

void ProbeRecorder::write(double time, const Particles& particles) {
  if (probes_.empty()) return;
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    const auto found = std::find(particles.id.begin(), particles.id.end(), particle_id_[k]);
    if (found == particles.id.end()) continue;  // the particle has left through an outflow
    const auto i = static_cast<std::size_t>(found - particles.id.begin());
    std::string line = fmt::format("{:.17g},{},{:.17g},{:.17g}", time, probes_[k].name,
                                   particles.x[i], particles.y[i]);
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      line += ',';
      if (records_column_[k][c]) line += fmt::format("{:.17g}", columns_[c].value(particles, i));
    }
    write_line(line);
  }
}

void ProbeRecorder::write_line(const std::string& line) {
  if (std::fputs(line.c_str(), file_) < 0 || std::fputc('\n', file_) == EOF ||
      std::fflush(file_) != 0)
    throw InputError(fmt::format("cannot write to probe file '{}'", path_.string()));
}

}  // namespace tessera
