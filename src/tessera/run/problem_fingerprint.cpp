#include "tessera/run/problem_fingerprint.hpp"

#include <cstring>
#include <string>
#include <vector>

namespace tessera {

namespace {

// FNV-1a over bytes.
class Fingerprint {
 public:
  void add_bytes(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) hash_ = (hash_ ^ bytes[k]) * 1099511628211ULL;
  }
  void add(double value) { add_bytes(&value, sizeof value); }
  void add(int value) { add_bytes(&value, sizeof value); }
  void add(const std::string& text) {
    add(static_cast<int>(text.size()));
    add_bytes(text.data(), text.size());
  }
  template <class T>
  void add(const std::vector<T>& values) {
    add(static_cast<int>(values.size()));
    add_bytes(values.data(), values.size() * sizeof(T));
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

}  // namespace

std::uint64_t problem_fingerprint(const Problem& problem) {
  Fingerprint f;
  const Domain& d = problem.domain;
  for (double v : {d.x_min, d.x_max, d.y_min, d.y_max}) f.add(v);
  for (const Side side : kSides) f.add(static_cast<int>(d.kind(side)));
  for (const Material& m : problem.materials) f.add(m.name);
  for (const InflowSpec& s : problem.run.inflow)
    for (double v : {s.from, s.to, s.speed, s.spacing, s.density}) f.add(v);
  const Particles& p = problem.particles;
  for (const auto* a : {&p.x, &p.y, &p.u, &p.v, &p.density, &p.internal_energy}) f.add(*a);
  f.add(p.material);
  f.add(p.is_void);
  return f.value();
}

}  // namespace tessera
