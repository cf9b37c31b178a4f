#pragma once
// The deck's [[material]] tables -> the material table (name, EOS, Hugoniot slope, strength).
// A table with `library = "<name>"` takes every key it does not give from that entry of the
// materials library (setup/material_library.hpp).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/material/material.hpp"
#include "tessera/setup/deck_reader.hpp"
#include "tessera/setup/material_library.hpp"

namespace tessera {

MaterialTable read_materials(TableReader& deck);

// One library entry, validated as a deck material, with its key properties at the reference
// state (density, zero specific internal energy).
struct LibraryMaterialSummary {
  std::string name, source, eos;
  double reference_density = 0.0;  // [kg/m^3]; 0 for an ideal gas, which has none
  double sound_speed = 0.0;        // c0 at the reference state [m/s]
  double shear_modulus = 0.0;      // G [Pa]; 0 without strength
  double yield_stress = 0.0;       // Y^0 [Pa]; 0 without strength
};

std::vector<LibraryMaterialSummary> summarize_material_library(const MaterialLibrary& library);

// Index of the material with this name, if there is one.
std::optional<int> find_material(const MaterialTable& materials, std::string_view name);

}  // namespace tessera
