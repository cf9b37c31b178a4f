#include "tessera/io/csv_export.hpp"

#include <iterator>
#include <string>

#include <fmt/format.h>

#include "tessera/io/atomic_file.hpp"
#include "tessera/strength/yield_criterion.hpp"

namespace tessera {

namespace {

std::string particle_table(const SnapshotData& snapshot) {
  const Particles& p = snapshot.particles;
  std::string table =
      "id,x,y,u,v,material,is_void,mass,density,pressure,internal_energy,sound_speed,"
      "plastic_strain,volume_error,deviatoric_xx,deviatoric_yy,deviatoric_xy,stress_xx,stress_yy,"
      "von_mises,yield_ratio,temperature,failed\n";
  auto out = std::back_inserter(table);
  for (std::size_t i = 0; i < p.size(); ++i)
    fmt::format_to(out, "{},{:.17g},{:.17g},{:.17g},{:.17g},{},{},{:.17g},{:.17g},{:.17g},{:.17g},"
                   "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n",
                   p.id[i], p.x[i], p.y[i], p.u[i], p.v[i], p.material[i], int{p.is_void[i]}, p.mass[i],
                   p.density[i], p.pressure[i], p.internal_energy[i], p.sound_speed[i],
                   p.plastic_strain[i], snapshot.volume_error[i], p.deviatoric_xx[i],
                   p.deviatoric_yy[i], p.deviatoric_xy[i],
                   -p.pressure[i] + p.deviatoric_xx[i],  // total stress, eq. (3)
                   -p.pressure[i] + p.deviatoric_yy[i],
                   von_mises_stress(p.deviatoric_xx[i], p.deviatoric_yy[i], p.deviatoric_xy[i]),
                   snapshot.yield_ratio[i], snapshot.temperature[i], int{p.failed[i]});
  return table;
}

}  // namespace

void export_particles_csv(const SnapshotData& snapshot, const std::filesystem::path& path) {
  write_text_atomically(path, "particle table", particle_table(snapshot));
}

}  // namespace tessera
