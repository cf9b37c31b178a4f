#pragma once
// The volumetric error, eq. (46): V_ERR = (V_geom - V_thermo) / V_thermo, V_thermo = m / rho.
#include <vector>

// V_geom is the cell's volume in the geometry of the run (mesh/coordinates.hpp).
#include "tessera/core/particles.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

double volume_error(const Mesh& mesh, const Coordinates& coordinates, const Particles& particles,
                    int cell);

// The volumetric error of every cell, in particle order.
std::vector<double> volume_errors(const Mesh& mesh, const Coordinates& coordinates,
                                  const Particles& particles);

// The largest |V_ERR| over material cells that share a face with void: what the void's piston
// (eqs 47-48) holds down. 0 when there is no free surface.
double largest_surface_volume_error(const Mesh& mesh, const Coordinates& coordinates,
                                    const Particles& particles);

}  // namespace tessera
