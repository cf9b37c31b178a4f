#include "tessera/setup/probes_from_deck.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "tessera/diagnostics/particle_fields.hpp"

namespace tessera {

namespace {

// A probe name is one CSV cell, written as is.
bool fits_a_csv_cell(const std::string& name) {
  return name.find_first_of(",\"\n\r") == std::string::npos;
}

std::string read_name(TableReader& probe, std::size_t index) {
  if (!probe.has("name")) return fmt::format("probe_{}", index);
  std::string name = probe.require_string("name");
  if (!fits_a_csv_cell(name)) probe.fail("name", "must not contain a comma, quote or newline");
  return name;
}

std::vector<std::string> read_fields(TableReader& probe, const toml::table& table) {
  probe.has("fields");
  const toml::node* node = table.get("fields");
  const std::string allowed = fmt::format("allowed: {}", particle_field_names());
  if (node == nullptr) probe.fail("fields", fmt::format("an array of field names; {}", allowed));
  const toml::array* array = node->as_array();
  const auto is_string = [](const toml::node& element) { return element.is_string(); };
  if (array == nullptr || array->empty() || !std::all_of(array->begin(), array->end(), is_string))
    probe.fail("fields", fmt::format("must be a non-empty array of field names ({})", allowed));
  std::vector<std::string> fields;
  for (const toml::node& element : *array) {
    std::string name = element.value_exact<std::string>().value();
    if (!find_particle_field(name))
      probe.fail("fields", fmt::format("unknown field '{}' ({})", name, allowed));
    if (std::find(fields.begin(), fields.end(), name) != fields.end())
      probe.fail("fields", fmt::format("field '{}' is listed twice", name));
    fields.push_back(std::move(name));
  }
  return fields;
}

}  // namespace

std::vector<ProbeSpec> read_probes(TableReader& deck, const toml::table& document,
                                   std::shared_ptr<const DeckSource> source,
                                   const Domain& domain) {
  if (!deck.has("probe")) return {};
  const toml::node* node = document.get("probe");
  if (!node->is_array_of_tables()) deck.fail("probe", "must be an array of tables [[probe]]");
  std::vector<ProbeSpec> probes;
  const toml::array& tables = *node->as_array();
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const toml::table& table = *tables[k].as_table();
    TableReader probe(table, fmt::format("probe[{}]", k), source);
    ProbeSpec spec;
    spec.name = read_name(probe, k);
    const Vec2 position = probe.require_vec2("position");
    if (!domain.contains(position[0], position[1]))
      probe.fail("position", fmt::format("must lie inside the domain x in ({}, {}), y in ({}, {})",
                                         domain.x_min, domain.x_max, domain.y_min, domain.y_max));
    spec.x = position[0];
    spec.y = position[1];
    spec.fields = read_fields(probe, table);
    probe.reject_unknown_keys();
    const auto same_name = [&](const ProbeSpec& other) { return other.name == spec.name; };
    if (std::any_of(probes.begin(), probes.end(), same_name))
      probe.fail("name", fmt::format("another [[probe]] is already named '{}'", spec.name));
    probes.push_back(std::move(spec));
  }
  return probes;
}

}  // namespace tessera
