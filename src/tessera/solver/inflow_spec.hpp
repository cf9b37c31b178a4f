#pragma once
// An inflow aperture (paper section 4.4, Fig. 11): a segment of one wall of the box through
// which new particles enter, a layer at a time, moving inward along the wall's normal. The
// paper admits void particles at the impact velocity "to maintain the integrity of the
// computational mesh"; any material may enter.

#include "tessera/core/domain.hpp"

namespace tessera {

struct InflowSpec {
  Side wall = Side::x_min;      // a wall side of the box
  double from = 0.0, to = 0.0;   // [m] the segment, as the coordinate along the wall
  double speed = 0.0;            // [m/s] inward, normal to the wall
  double spacing = 0.0;          // [m] between layers (normal to the wall)
  int material = 0;              // index into the material table
  bool is_void = true;           // void particles (section 3.5)
  double density = 0.0;          // [kg/m^3]
  double internal_energy = 0.0;  // [J/kg]
};

}  // namespace tessera
