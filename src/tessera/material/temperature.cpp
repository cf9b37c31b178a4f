#include "tessera/material/temperature.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

namespace {
// The table spans rho0 / 2 to 4 rho0: one octave down and two up, kStepsPerOctave each.
constexpr int kStepsPerOctave = 400, kOctavesDown = 1, kOctavesUp = 2;
}  // namespace

TemperatureModel::TemperatureModel(const EquationOfState& eos, double specific_heat,
                                   double room_temperature)
    : specific_heat_(specific_heat), room_temperature_(room_temperature) {
  const double rho0 = eos.reference_density();
  if (!(rho0 > 0.0)) return;  // no reference state: e is all thermal
  // de/drho = p(rho, e) / rho^2 along an isentrope (de = -p dV); in x = log rho,
  // de/dx = p / rho. Upward and downward from (rho0, 0), on a grid uniform in x.
  const double x0 = std::log(rho0), h = std::log(2.0) / kStepsPerOctave;
  auto slope = [&](double x, double e) {
    const double rho = std::exp(x);
    return eos.pressure(rho, e) / rho;
  };
  auto integrate = [&](double step, int steps) {
    std::vector<double> e_values{0.0};
    double x = x0, e = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double k1 = slope(x, e), k2 = slope(x + 0.5 * step, e + 0.5 * step * k1);
      const double k3 = slope(x + 0.5 * step, e + 0.5 * step * k2), k4 = slope(x + step, e + step * k3);
      e += step / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      x += step;
      e_values.push_back(e);
    }
    return e_values;
  };
  const std::vector<double> upward = integrate(h, kOctavesUp * kStepsPerOctave);
  const std::vector<double> downward = integrate(-h, kOctavesDown * kStepsPerOctave);
  // Lowest density first: downward reversed, then upward without its repeated rho0.
  isentrope_.assign(downward.rbegin(), downward.rend());
  isentrope_.insert(isentrope_.end(), upward.begin() + 1, upward.end());
  log_rho_min_ = x0 - h * kOctavesDown * kStepsPerOctave;
  log_step_ = h;
  slope_.resize(isentrope_.size());
  for (std::size_t k = 0; k < isentrope_.size(); ++k)
    slope_[k] = slope(log_rho_min_ + h * static_cast<double>(k), isentrope_[k]);
}

double TemperatureModel::isentrope_energy(double density) const {
  if (isentrope_.empty()) return 0.0;
  const double at = (std::log(density) - log_rho_min_) / log_step_;
  if (at <= 0.0) return isentrope_.front();
  const auto last = static_cast<double>(isentrope_.size() - 1);
  if (at >= last) return isentrope_.back();
  // Cubic Hermite in log rho, with the isentrope's own slopes p / rho at the two points.
  const auto k = static_cast<std::size_t>(at);
  const double t = at - static_cast<double>(k), t2 = t * t, t3 = t2 * t;
  return (2.0 * t3 - 3.0 * t2 + 1.0) * isentrope_[k] + (t3 - 2.0 * t2 + t) * log_step_ * slope_[k] +
         (-2.0 * t3 + 3.0 * t2) * isentrope_[k + 1] + (t3 - t2) * log_step_ * slope_[k + 1];
}

double TemperatureModel::temperature(double density, double internal_energy) const {
  if (isentrope_.empty()) return internal_energy / specific_heat_;
  return room_temperature_ + (internal_energy - isentrope_energy(density)) / specific_heat_;
}

}  // namespace tessera
