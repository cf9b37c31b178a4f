#include "tessera/setup/materials_from_deck.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>

#include "tessera/core/error.hpp"
#include "tessera/eos/ideal_gas.hpp"
#include "tessera/eos/mie_gruneisen.hpp"
#include "tessera/eos/osborne.hpp"
#include "tessera/eos/stiffened_gas.hpp"
#include "tessera/strength/johnson_cook.hpp"
#include "tessera/strength/steinberg_guinan.hpp"

namespace tessera {

namespace {

constexpr std::array<std::string_view, 4> kEquationsOfState = {"ideal_gas", "stiffened_gas",
                                                               "mie_gruneisen", "osborne"};
constexpr std::array<std::string_view, 3> kStrengthModels = {"elastic_perfectly_plastic",
                                                             "johnson_cook", "steinberg_guinan"};
constexpr std::array<std::string_view, 2> kYieldCriteria = {"paper", "plane_strain_von_mises"};
constexpr double kNoTensionLimit = -std::numeric_limits<double>::infinity();

void read_ideal_gas(TableReader& table, Material& material) {
  material.eos = std::make_shared<IdealGas>(table.require_number("gamma", Range::greater_than(1)));
  material.hugoniot_slope = table.get_number(
      "hugoniot_slope", material.eos->default_hugoniot_slope(), Range::greater_than(0));
}

// The keys the stiffened gas and the Mie-Grueneisen EOS share; gruneisen_gamma must exceed
// `lowest_gamma` (1 for the stiffened gas's gamma0, 0 for Gamma0). Sets the Hugoniot slope.
struct ReferenceStateKeys {
  double reference_density, bulk_sound_speed, gruneisen_gamma, min_pressure;
};

ReferenceStateKeys read_reference_state(TableReader& table, Material& material, double lowest_gamma) {
  ReferenceStateKeys keys{};
  keys.reference_density = table.require_number("reference_density", Range::greater_than(0));
  keys.bulk_sound_speed = table.require_number("bulk_sound_speed", Range::greater_than(0));
  keys.gruneisen_gamma = table.require_number("gruneisen_gamma", Range::greater_than(lowest_gamma));
  keys.min_pressure =
      table.get_number("min_pressure", kNoTensionLimit, Range::closed(kNoTensionLimit, 0));
  material.hugoniot_slope = table.require_number("hugoniot_slope", Range::greater_than(0));
  return keys;
}

void read_stiffened_gas(TableReader& table, Material& material) {
  const ReferenceStateKeys k = read_reference_state(table, material, 1.0);
  material.eos = std::make_shared<StiffenedGas>(k.reference_density, k.bulk_sound_speed,
                                                k.gruneisen_gamma, material.hugoniot_slope,
                                                k.min_pressure);
}

// The Mie-Grueneisen EOS on a linear U_s = c0 + s u_p Hugoniot (eos/mie_gruneisen.hpp): the
// stiffened gas's keys, gruneisen_gamma being Gamma0 itself (> 0).
void read_mie_gruneisen(TableReader& table, Material& material) {
  const ReferenceStateKeys k = read_reference_state(table, material, 0.0);
  material.eos = std::make_shared<MieGruneisen>(k.reference_density, k.bulk_sound_speed,
                                                material.hugoniot_slope, k.gruneisen_gamma,
                                                k.min_pressure);
}

// Eq. (18)'s parameters, in the paper's g-cm-us units (pressures in Mbar), as section 4.2.1
// prints them.
void read_osborne(TableReader& table, Material& material) {
  OsborneParameters p{};
  p.a1 = table.require_number("a1", Range::greater_than(0));
  p.a2 = table.require_number("a2", Range::finite());
  p.a2_star = table.require_number("a2_star", Range::finite());
  p.b0 = table.require_number("b0", Range::finite());
  p.b1 = table.require_number("b1", Range::finite());
  p.b2 = table.require_number("b2", Range::finite());
  p.c0 = table.require_number("c0", Range::finite());
  p.c1 = table.require_number("c1", Range::finite());
  p.e0 = table.require_number("e0", Range::greater_than(0));
  p.rho0 = table.require_number("rho0", Range::greater_than(0));
  p.p_min = table.require_number("p_min", Range::closed(kNoTensionLimit, 0));
  material.hugoniot_slope = table.require_number("hugoniot_slope", Range::greater_than(0));
  material.eos = std::make_shared<Osborne>(p, material.hugoniot_slope);
}

// [material.strength]: the elastic-perfectly plastic solid of section 2.2 (SI units).
// model = "johnson_cook" (strength/johnson_cook.hpp): thermal softening needs the material's
// temperature (specific_heat).
std::shared_ptr<const StrengthModel> read_johnson_cook(TableReader& table, const Material& material,
                                                       double shear_modulus, double yield_stress) {
  JohnsonCookParameters p;
  p.shear_modulus = shear_modulus;
  p.yield_stress = yield_stress;
  p.hardening_modulus = table.get_number("hardening_modulus", 0.0, Range::at_least(0));
  p.hardening_exponent = table.get_number("hardening_exponent", 1.0, Range::greater_than(0));
  p.strain_rate_coefficient = table.get_number("strain_rate_coefficient", 0.0, Range::at_least(0));
  p.reference_strain_rate = table.get_number("reference_strain_rate", 1.0, Range::greater_than(0));
  p.thermal_softening = table.has("thermal_softening_exponent");
  if (p.thermal_softening) {
    p.thermal_softening_exponent =
        table.require_number("thermal_softening_exponent", Range::greater_than(0));
    if (!material.temperature)
      table.fail("thermal_softening_exponent",
                 "softens with temperature, but the material has none: give the material "
                 "specific_heat (J/kg/K) and room_temperature (K)");
    p.room_temperature = material.temperature->room_temperature();
    p.melt_temperature = table.require_number("melt_temperature", Range::greater_than(p.room_temperature));
  } else if (table.has("melt_temperature")) {
    table.fail("melt_temperature", "applies with thermal_softening_exponent (m) only");
  }
  return std::make_shared<JohnsonCook>(p);
}

// model = "steinberg_guinan" (strength/steinberg_guinan.hpp): pressure hardening needs the
// EOS's reference density; the thermal term and melting need the material's temperature.
std::shared_ptr<const StrengthModel> read_steinberg_guinan(TableReader& table, const Material& material,
                                                           double shear_modulus, double yield_stress) {
  SteinbergGuinanParameters p;
  p.shear_modulus = shear_modulus;
  p.yield_stress = yield_stress;
  p.reference_density = material.eos->reference_density();
  if (!(p.reference_density > 0.0))
    table.fail("model", "steinberg_guinan needs an equation of state with a reference density "
                        "(stiffened_gas, mie_gruneisen, osborne), not an ideal gas");
  p.max_yield_stress = table.get_number("max_yield_stress", std::numeric_limits<double>::infinity(),
                                        Range::at_least(yield_stress));
  p.hardening_coefficient = table.get_number("hardening_coefficient", 0.0, Range::at_least(0));
  p.hardening_exponent = table.get_number("hardening_exponent", 1.0, Range::greater_than(0));
  p.initial_plastic_strain = table.get_number("initial_plastic_strain", 0.0, Range::at_least(0));
  p.pressure_coefficient = table.get_number("pressure_coefficient", 0.0, Range::at_least(0));
  p.yield_pressure_coefficient =
      table.get_number("yield_pressure_coefficient", p.pressure_coefficient, Range::at_least(0));
  const bool thermal = table.has("temperature_coefficient") || table.has("melt_temperature");
  if (thermal && !material.temperature)
    table.fail(table.has("temperature_coefficient") ? "temperature_coefficient" : "melt_temperature",
               "depends on temperature, but the material has none: give the material "
               "specific_heat (J/kg/K) and room_temperature (K)");
  p.temperature_coefficient = table.get_number("temperature_coefficient", 0.0, Range::finite());
  if (material.temperature) p.reference_temperature = material.temperature->room_temperature();
  p.melts = table.has("melt_temperature");
  if (p.melts) {
    p.melt_temperature = table.require_number("melt_temperature", Range::greater_than(p.reference_temperature));
    p.melt_exponent = table.require_number("melt_exponent", Range::finite());
    p.melt_gruneisen_gamma = table.require_number("melt_gruneisen_gamma", Range::greater_than(0));
  } else {
    for (const char* key : {"melt_exponent", "melt_gruneisen_gamma"})
      if (table.has(key)) table.fail(key, "applies with melt_temperature (T_m0) only");
  }
  return std::make_shared<SteinbergGuinan>(p);
}

void read_strength(TableReader& table, Material& material) {
  const std::string model = table.require_string_choice("model", kStrengthModels);
  const double shear_modulus = table.require_number("shear_modulus", Range::greater_than(0));
  const double yield_stress = table.require_number("yield_stress", Range::greater_than(0));
  material.yield_criterion = table.get_string_choice("yield_criterion", "paper", kYieldCriteria) == "paper"
                                 ? YieldCriterion::paper
                                 : YieldCriterion::plane_strain_von_mises;
  if (model == "johnson_cook")
    material.strength = read_johnson_cook(table, material, shear_modulus, yield_stress);
  else if (model == "steinberg_guinan")
    material.strength = read_steinberg_guinan(table, material, shear_modulus, yield_stress);
  else
    material.strength = std::make_shared<ElasticPerfectlyPlastic>(shear_modulus, yield_stress);
  table.reject_unknown_keys();
}

// [material.failure]: spall (material/tensile_failure.hpp). At least one of the two limits.
void read_failure(TableReader& table, Material& material) {
  if (!table.has("spall_strength") && !table.has("principal_stress_limit"))
    table.fail_table("gives no criterion: set spall_strength (Pa, on the mean stress -p) and/or "
                     "principal_stress_limit (Pa, on the largest principal stress)");
  TensileFailure failure;
  if (table.has("spall_strength"))
    failure.spall_strength = table.require_number("spall_strength", Range::greater_than(0));
  if (table.has("principal_stress_limit"))
    failure.principal_stress_limit =
        table.require_number("principal_stress_limit", Range::greater_than(0));
  table.reject_unknown_keys();
  material.failure = failure;
}

// specific_heat and room_temperature: the material then has a temperature
// (material/temperature.hpp).
void read_temperature(TableReader& table, Material& material) {
  const bool ideal_gas = !(material.eos->reference_density() > 0.0);
  if (!table.has("specific_heat")) {
    if (table.has("room_temperature"))
      table.fail("room_temperature", "needs specific_heat too (J/kg/K): a temperature is "
                                     "T_room + (thermal energy) / c_v");
    return;
  }
  const double specific_heat = table.require_number("specific_heat", Range::greater_than(0));
  if (ideal_gas && table.has("room_temperature"))
    table.fail("room_temperature", "does not apply to an ideal gas, whose internal energy is all "
                                   "thermal (T = e / c_v): remove the key");
  const double room_temperature = table.get_number("room_temperature", 293.15, Range::greater_than(0));
  material.temperature =
      std::make_shared<TemperatureModel>(*material.eos, specific_heat, room_temperature);
}

Material read_material(TableReader& table, std::string name) {
  Material material;
  material.name = std::move(name);
  if (table.has("source")) table.require_string("source");  // where the numbers come from
  const std::string eos = table.require_string_choice("eos", kEquationsOfState);
  if (eos == "ideal_gas")
    read_ideal_gas(table, material);
  else if (eos == "stiffened_gas")
    read_stiffened_gas(table, material);
  else if (eos == "mie_gruneisen")
    read_mie_gruneisen(table, material);
  else
    read_osborne(table, material);
  read_temperature(table, material);
  if (auto strength = table.get_table("strength")) read_strength(*strength, material);
  if (auto failure = table.get_table("failure")) read_failure(*failure, material);
  table.reject_unknown_keys();
  return material;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string joined;
  for (const auto& name : names) joined += fmt::format("{}'{}'", joined.empty() ? "" : ", ", name);
  return joined;
}

// library = "<name>": the library entry supplies every key the deck's table does not give;
// the equation of state cannot be changed (a different EOS needs different parameters).
void use_library_entry(TableReader& table, std::optional<MaterialLibrary>& library) {
  if (!table.has("library")) return;
  const std::string name = table.require_string("library");
  if (!library) {
    try {
      library = load_material_library(material_library_path());
    } catch (const InputError& error) {
      table.fail("library", error.what());
    }
  }
  const toml::table* entry = library->entry(name);
  if (entry == nullptr)
    table.fail("library", fmt::format("no such entry in the materials library {} (entries: {})",
                                      library->path.string(), join_names(library->names())));
  const std::string library_eos = (*entry)["eos"].value_or(std::string());
  if (table.has("eos") && table.require_string_choice("eos", kEquationsOfState) != library_eos)
    table.fail("eos", fmt::format("differs from library entry '{}' (eos = '{}'): a library "
                                  "material keeps its equation of state; define the material "
                                  "in full to use another",
                                  name, library_eos));
  table.fall_back_to(*entry, library->source);
}

double reference_density(const toml::table& entry) {
  if (const auto rho = entry["reference_density"].value<double>()) return *rho;
  return 1000.0 * entry["rho0"].value_or(0.0);  // Osborne's g/cm^3
}

}  // namespace

std::vector<LibraryMaterialSummary> summarize_material_library(const MaterialLibrary& library) {
  std::vector<LibraryMaterialSummary> summaries;
  for (const std::string& name : library.names()) {
    const toml::table& entry = *library.entry(name);
    TableReader table(entry, name, library.source);
    LibraryMaterialSummary summary;
    summary.name = name;
    summary.source = table.require_string("source");
    const Material material = read_material(table, name);
    summary.eos = material.eos->name();
    summary.reference_density = reference_density(entry);
    if (summary.reference_density > 0.0)
      summary.sound_speed =
          std::sqrt(material.eos->sound_speed_squared(summary.reference_density, 0.0));
    if (material.has_strength()) {
      const StrengthState reference{summary.reference_density, 0.0, 0.0, 0.0};
      summary.shear_modulus = material.strength->shear_modulus(reference);
      summary.yield_stress = material.strength->yield_stress(reference);
    }
    summaries.push_back(summary);
  }
  return summaries;
}

MaterialTable read_materials(TableReader& deck) {
  MaterialTable materials;
  std::optional<MaterialLibrary> library;  // read when a material first asks for it
  for (TableReader& table : deck.require_array_of_tables("material")) {
    std::string name = table.require_string("name");
    use_library_entry(table, library);
    Material material = read_material(table, std::move(name));
    if (find_material(materials, material.name))
      table.fail("name", "a material of this name is already defined");
    materials.push_back(std::move(material));
  }
  return materials;
}

std::optional<int> find_material(const MaterialTable& materials, std::string_view name) {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

}  // namespace tessera
