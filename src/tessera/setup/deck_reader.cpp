#include "tessera/setup/deck_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <regex>
#include <sstream>

#include "tessera/core/error.hpp"

namespace tessera {

namespace {

// True if one key path lies inside the other ("region[1]" and "region[1].density").
bool nested(std::string_view outer, std::string_view inner) {
  if (outer.size() > inner.size()) std::swap(outer, inner);
  if (!inner.starts_with(outer)) return false;
  return inner.size() == outer.size() || inner[outer.size()] == '.' || inner[outer.size()] == '[';
}

// "<deck>:<line>:<column>" for a node read from the file; "<deck>: override '<text>'" for a
// node an override put there (such nodes have no source position).
std::string location(const DeckSource& source, std::string_view key_path,
                     const toml::source_region& region) {
  if (region.begin.line > 0)
    return fmt::format("{}:{}:{}", source.path, region.begin.line, region.begin.column);
  for (const auto& [path, text] : source.overrides)
    if (nested(path, key_path)) return fmt::format("{}: override '{}'", source.path, text);
  return source.path;
}

// Shortest round-trip form, with a decimal point as TOML writes floats: 0.1, 1.0, 1e-05.
std::string format_float(double x) {
  std::string text = fmt::format("{}", x);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // not 1e+300, inf, nan
  return text;
}

std::string describe_value(const toml::node& node) {
  if (const auto x = node.value_exact<double>()) return format_float(*x);
  if (node.is_table()) return "a table";
  if (node.is_array_of_tables()) return "an array of tables";
  if (const toml::array* array = node.as_array()) {  // on one line, as the deck wrote it
    std::string text;
    for (const toml::node& element : *array)
      text += (text.empty() ? "" : ", ") + describe_value(element);
    return text.empty() ? "[]" : "[ " + text + " ]";
  }
  std::ostringstream text;
  node.visit([&](const auto& concrete) { text << concrete; });
  return text.str();
}

std::string join(std::span<const std::string_view> words, std::string_view quote) {
  std::string joined;
  for (const auto& word : words)
    joined += fmt::format("{}{}{}{}", joined.empty() ? "" : ", ", quote, word, quote);
  return joined;
}

std::string format_bound(double x) { return fmt::format("{}", x); }

struct KeysAsked {
  std::mutex mutex;
  std::set<std::string> paths;
};

KeysAsked& keys_asked() {
  static KeysAsked keys;
  return keys;
}

}  // namespace

std::set<std::string> keys_asked_so_far() {
  KeysAsked& keys = keys_asked();
  const std::lock_guard lock(keys.mutex);
  return keys.paths;
}

bool Range::contains(double x) const {
  const bool above = min_inclusive ? x >= min : x > min;
  const bool below = max_inclusive ? x <= max : x < max;
  return above && below;  // NaN fails both
}

std::string Range::describe() const {
  const bool has_min = std::isfinite(min) || min_inclusive;
  const bool has_max = std::isfinite(max) || max_inclusive;
  if (has_min && has_max)
    return fmt::format("in {}{}, {}{}", min_inclusive ? '[' : '(', format_bound(min),
                       format_bound(max), max_inclusive ? ']' : ')');
  if (has_min) return fmt::format("{} {}", min_inclusive ? ">=" : ">", format_bound(min));
  if (has_max) return fmt::format("{} {}", max_inclusive ? "<=" : "<", format_bound(max));
  return "finite";
}

TableReader::TableReader(const toml::table& table, std::string key_path,
                         std::shared_ptr<const DeckSource> source)
    : table_(&table), key_path_(std::move(key_path)), source_(std::move(source)) {}

void TableReader::record(std::string_view key) {
  if (std::find(schema_keys_.begin(), schema_keys_.end(), key) != schema_keys_.end()) return;
  schema_keys_.emplace_back(key);
  static const std::regex element_index(R"(\[[0-9]+\])");
  KeysAsked& keys = keys_asked();
  const std::lock_guard lock(keys.mutex);
  keys.paths.insert(std::regex_replace(child_path(key), element_index, ""));
}

const toml::node* TableReader::find(std::string_view key) const {
  if (const toml::node* own = table_->get(key)) return own;
  return defaults_ ? defaults_->get(key) : nullptr;
}

void TableReader::fall_back_to(const toml::table& defaults,
                               std::shared_ptr<const DeckSource> source) {
  defaults_ = &defaults;
  defaults_source_ = std::move(source);
}

std::string TableReader::child_path(std::string_view key) const {
  return key_path_.empty() ? std::string(key) : fmt::format("{}.{}", key_path_, key);
}

bool TableReader::has(std::string_view key) {
  record(key);
  return find(key) != nullptr;
}

void TableReader::fail(std::string_view key, std::string_view message) const {
  const toml::node* node = find(key);
  if (node == nullptr) fail_missing(key, message);
  const DeckSource& source = table_->contains(key) ? *source_ : *defaults_source_;
  const std::string path = child_path(key);
  throw InputError(fmt::format("{}: {} = {}: {}", location(source, path, node->source()), path,
                               describe_value(*node), message));
}

void TableReader::fail_table(std::string_view message) const {
  const std::string where = location(*source_, key_path_, table_->source());
  if (key_path_.empty()) throw InputError(fmt::format("{}: {}", where, message));
  throw InputError(fmt::format("{}: {}: {}", where, key_path_, message));
}

void TableReader::fail_missing(std::string_view key, std::string_view expected) const {
  const std::string where = location(*source_, key_path_, table_->source());
  throw InputError(
      fmt::format("{}: {}: missing required key ({})", where, child_path(key), expected));
}

double TableReader::number_value(std::string_view key, const toml::node& node,
                                 const Range& allowed) const {
  if (!node.is_number()) fail(key, fmt::format("must be a number {}", allowed.describe()));
  const double x = node.value<double>().value();  // integers are numbers too
  if (!allowed.contains(x))
    fail(key, fmt::format("must be {}{}", std::isfinite(x) ? "" : "a finite number ",
                          allowed.describe()));
  return x;
}

double TableReader::get_number(std::string_view key, double default_value, const Range& allowed) {
  record(key);
  const toml::node* node = find(key);
  return node ? number_value(key, *node, allowed) : default_value;
}

double TableReader::require_number(std::string_view key, const Range& allowed) {
  record(key);
  const toml::node* node = find(key);
  if (node == nullptr) fail_missing(key, fmt::format("a number {}", allowed.describe()));
  return number_value(key, *node, allowed);
}

long TableReader::get_integer(std::string_view key, long default_value, long min, long max) {
  record(key);
  const toml::node* node = find(key);
  if (node == nullptr) return default_value;
  const std::string allowed = max == std::numeric_limits<long>::max()
                                  ? fmt::format(">= {}", min)
                                  : fmt::format("in [{}, {}]", min, max);
  if (!node->is_integer()) fail(key, fmt::format("must be an integer {}", allowed));
  const auto n = node->value_exact<std::int64_t>().value();
  if (n < min || n > max) fail(key, fmt::format("must be {}", allowed));
  return static_cast<long>(n);
}

std::string TableReader::require_string(std::string_view key) {
  record(key);
  const toml::node* node = find(key);
  if (node == nullptr) fail_missing(key, "a string");
  if (!node->is_string()) fail(key, "must be a string");
  std::string text = node->value_exact<std::string>().value();
  if (text.empty()) fail(key, "must not be empty");
  return text;
}

bool TableReader::get_bool(std::string_view key, bool default_value) {
  record(key);
  const toml::node* node = find(key);
  if (node == nullptr) return default_value;
  const auto value = node->value_exact<bool>();
  if (!value) fail(key, "must be true or false");
  return *value;
}

std::string TableReader::get_string_choice(std::string_view key, std::string_view default_value,
                                           std::span<const std::string_view> allowed) {
  if (!has(key)) return std::string(default_value);
  return require_string_choice(key, allowed);
}

std::string TableReader::require_string_choice(std::string_view key,
                                               std::span<const std::string_view> allowed) {
  record(key);
  const toml::node* node = find(key);
  const std::string choices = join(allowed, "'");
  if (node == nullptr) fail_missing(key, fmt::format("one of {}", choices));
  const auto text = node->value_exact<std::string>();
  if (!text) fail(key, fmt::format("must be a string, one of {}", choices));
  if (std::find(allowed.begin(), allowed.end(), *text) == allowed.end())
    fail(key, fmt::format("unknown choice (allowed: {})", choices));
  return *text;
}

Vec2 TableReader::require_interval(std::string_view min_key, std::string_view max_key) {
  const double lower = require_number(min_key, Range::finite());
  const double upper = require_number(max_key, Range::finite());
  if (!(upper > lower))
    fail(max_key, fmt::format("must be greater than {} = {}", child_path(min_key), lower));
  return {lower, upper};
}

Vec2 TableReader::vec2_value(std::string_view key, const toml::node& node) const {
  const toml::array* array = node.as_array();
  const auto is_number = [](const toml::node& element) { return element.is_number(); };
  if (array == nullptr || array->size() != 2 ||
      !std::all_of(array->begin(), array->end(), is_number))
    fail(key, "must be a pair of numbers [x, y]");
  Vec2 pair{};
  for (std::size_t i = 0; i < 2; ++i) {
    pair[i] = (*array)[i].value<double>().value();
    if (!std::isfinite(pair[i])) fail(key, "must be a pair of finite numbers [x, y]");
  }
  return pair;
}

Vec2 TableReader::get_vec2(std::string_view key, Vec2 default_value) {
  record(key);
  const toml::node* node = find(key);
  return node ? vec2_value(key, *node) : default_value;
}

Vec2 TableReader::require_vec2(std::string_view key) {
  record(key);
  const toml::node* node = find(key);
  if (node == nullptr) fail_missing(key, "a pair of numbers [x, y]");
  return vec2_value(key, *node);
}

std::vector<Vec2> TableReader::require_vec2_list(std::string_view key, std::size_t min_count) {
  record(key);
  const toml::node* node = find(key);
  const std::string expected = fmt::format("a list of at least {} pairs [[x, y], ...]", min_count);
  if (node == nullptr) fail_missing(key, expected);
  const toml::array* array = node->as_array();
  if (array == nullptr || array->size() < min_count) fail(key, fmt::format("must be {}", expected));
  std::vector<Vec2> pairs;
  for (const toml::node& element : *array) {
    const toml::array* pair = element.as_array();
    const auto is_finite = [](const toml::node& x) {
      return x.is_number() && std::isfinite(x.value<double>().value());
    };
    if (pair == nullptr || pair->size() != 2 || !std::all_of(pair->begin(), pair->end(), is_finite))
      fail(key, fmt::format("element {} must be a pair of finite numbers [x, y]", pairs.size()));
    pairs.push_back({(*pair)[0].value<double>().value(), (*pair)[1].value<double>().value()});
  }
  return pairs;
}

std::optional<TableReader> TableReader::get_table(std::string_view key) {
  if (!has(key)) return std::nullopt;
  return require_table(key);
}

TableReader TableReader::require_table(std::string_view key) {
  record(key);
  const toml::node* node = find(key);
  if (node == nullptr) fail_missing(key, fmt::format("a table [{}]", child_path(key)));
  if (!node->is_table()) fail(key, fmt::format("must be a table [{}]", child_path(key)));
  const bool own = table_->contains(key);
  TableReader child(*node->as_table(), child_path(key), own ? source_ : defaults_source_);
  const toml::node* fallback = own && defaults_ ? defaults_->get(key) : nullptr;
  if (fallback != nullptr && fallback->is_table())
    child.fall_back_to(*fallback->as_table(), defaults_source_);
  return child;
}

std::vector<TableReader> TableReader::require_array_of_tables(std::string_view key) {
  record(key);
  const toml::node* node = table_->get(key);
  const std::string path = child_path(key);
  if (node == nullptr) fail_missing(key, fmt::format("one or more tables [[{}]]", path));
  if (!node->is_array_of_tables() || node->as_array()->empty())
    fail(key, fmt::format("must be one or more tables [[{}]]", path));
  std::vector<TableReader> readers;
  const toml::array& array = *node->as_array();
  for (std::size_t i = 0; i < array.size(); ++i)
    readers.emplace_back(*array[i].as_table(), fmt::format("{}[{}]", path, i), source_);
  return readers;
}

void TableReader::reject_unknown_keys() const {
  const auto reject_in = [&](const toml::table& table, const DeckSource& source) {
    for (const auto& [key, node] : table) {
      if (std::find(schema_keys_.begin(), schema_keys_.end(), key.str()) != schema_keys_.end())
        continue;
      const std::string path = child_path(key.str());
      std::string allowed;
      for (const auto& known : schema_keys_) allowed += (allowed.empty() ? "" : ", ") + known;
      throw InputError(fmt::format("{}: unknown key '{}' (allowed: {})",
                                   location(source, path, node.source()), path, allowed));
    }
  };
  reject_in(*table_, *source_);
  if (defaults_) reject_in(*defaults_, *defaults_source_);
}

}  // namespace tessera
