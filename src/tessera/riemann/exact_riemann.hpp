#pragma once
// Exact Riemann solver for the stiffened gas in Toro's form p = (gamma - 1) rho e - gamma p_inf
// (an ideal gas when p_inf = 0), after Toro, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", ch. 4, with p + p_inf in place of p throughout (docs/method.md, "Reference solutions
// for the tests"). A reference for tests: star state by Newton iteration on Toro's pressure
// function, and the full similarity solution (shocks, rarefaction fans, contact) by sample().
namespace tessera {

struct ExactGasState {
  double density;   // [kg/m^3]
  double velocity;  // [m/s]
  double pressure;  // [Pa]
};

class ExactRiemannProblem {
 public:
  // Throws InputError for a non-physical state (rho <= 0, p + p_inf <= 0, gamma <= 1) or
  // data that generate a vacuum (Toro eq. 4.40).
  ExactRiemannProblem(const ExactGasState& left, const ExactGasState& right, double gamma,
                      double p_inf = 0.0);

  double star_pressure() const { return star_pressure_; }
  double star_velocity() const { return star_velocity_; }
  // The state at xi = (x - x0) / t (Toro section 4.5).
  ExactGasState sample(double xi) const;

 private:
  double shifted_pressure_function(double p_bar, bool left_side, double* derivative) const;
  ExactGasState sample_left(double xi) const;
  ExactGasState sample_right(double xi) const;

  ExactGasState left_, right_;
  double gamma_, p_inf_;
  double left_sound_speed_, right_sound_speed_;
  double star_pressure_, star_velocity_;
};

}  // namespace tessera
