#include "common/config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.hpp"

namespace ogmp {
namespace {

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date/time";
  }
}

std::string parse_error_text(const toml::parse_error& e, const std::string& origin) {
  std::ostringstream os;
  os << origin << ":" << e.source().begin.line << ":" << e.source().begin.column
     << ": malformed TOML: " << e.description();
  return os.str();
}

std::string join(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

}  // namespace

Config Config::from_file(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> chain;
  return from_file_with_bases(file, chain);
}

// `chain`: the files being loaded, outermost first, to name a cycle of bases.
Config Config::from_file_with_bases(const std::filesystem::path& file,
                                    std::vector<std::filesystem::path>& chain) {
  std::ifstream in(file);
  if (!in) {
    if (chain.empty()) throw Error("cannot open config file '" + file.string() + "'");
    throw Error(chain.back().string() + ": cannot open its base file '" + file.string() + "'");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  Config own = from_string(ss.str(), file.string());
  const toml::node* base = own.table_.get("base");
  if (base == nullptr) return own;
  if (!base->is_string())
    throw Error(file.string() + ": 'base' must be a string naming a TOML file");
  const std::filesystem::path here = std::filesystem::weakly_canonical(file);
  for (const auto& f : chain) {
    if (f == here) {
      std::string cycle;
      for (const auto& g : chain) cycle += g.string() + " -> ";
      throw Error(file.string() + ": its base files form a cycle: " + cycle + here.string());
    }
  }
  chain.push_back(here);
  Config c = from_file_with_bases(file.parent_path() / *base->value<std::string>(), chain);
  chain.pop_back();
  own.table_.erase("base");
  c.overlay_table(own.table_, c.table_, "", file.string(), true);
  return c;
}

Config Config::from_string(std::string_view text, const std::string& origin) {
  Config c;
  try {
    c.table_ = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    throw Error(parse_error_text(e, origin));
  }
  c.record_origins(c.table_, "", origin);
  return c;
}

void Config::record_origins(const toml::table& t, const std::string& prefix,
                            const std::string& origin) {
  for (auto&& [k, v] : t) {
    const std::string key = join(prefix, k.str());
    if (const auto* sub = v.as_table()) {
      record_origins(*sub, key, origin);
    } else {
      origins_[key] = origin;
    }
  }
}

void Config::overlay_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error("cannot open config file '" + file.string() + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  overlay_string(ss.str(), file.string());
}

void Config::overlay_string(std::string_view text, const std::string& origin) {
  toml::table user;
  try {
    user = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    throw Error(parse_error_text(e, origin));
  }
  overlay_table(user, table_, "", origin);
}

void Config::overlay_table(const toml::table& user, toml::table& into, const std::string& prefix,
                           const std::string& origin, bool allow_new_keys) {
  for (auto&& [k, v] : user) {
    const std::string key = join(prefix, k.str());
    toml::node* existing = into.get(k.str());
    if (existing == nullptr) {
      if (!allow_new_keys) throw Error(origin + ": unknown config key '" + key + "'");
      const std::string name(k.str());  // clang 14 cannot capture a structured binding
      v.visit([&](auto&& node) { into.insert(name, node); });
      if (const auto* sub = v.as_table()) {
        record_origins(*sub, key, origin);
      } else {
        origins_[key] = origin;
      }
      continue;
    }
    if (const auto* sub = v.as_table()) {
      auto* existing_table = existing->as_table();
      if (existing_table == nullptr) {
        throw Error(origin + ": config key '" + key + "' must be " + type_name(*existing) +
                    ", not a table");
      }
      overlay_table(*sub, *existing_table, key, origin, allow_new_keys);
      continue;
    }
    const bool numeric_widening = existing->is_floating_point() && v.is_integer();
    if (existing->type() != v.type() && !numeric_widening) {
      throw Error(origin + ": config key '" + key + "' must be " + type_name(*existing) + ", got " +
                  type_name(v));
    }
    if (numeric_widening) {
      into.insert_or_assign(k.str(), static_cast<double>(*v.value<int64_t>()));
    } else {
      // A copy of the key: clang 14 cannot capture a structured binding in a lambda.
      const std::string name(k.str());
      v.visit([&](auto&& value) { into.insert_or_assign(name, value); });
    }
    origins_[key] = origin;
  }
}

void Config::set(std::string_view assignment) {
  set(assignment, "--set " + std::string(assignment));
}

void Config::set(std::string_view assignment, const std::string& origin) {
  // A newline would start another TOML line: `--set "a=1\nb=2"` set b too, and wrote both into
  // the run's resolved config.toml. NUL and carriage returns have no use in a value either.
  const size_t control = assignment.find_first_of(std::string_view("\n\r\0", 3));
  if (control != std::string_view::npos) {
    const std::string key(assignment.substr(0, std::min(assignment.find('='), control)));
    throw Error("--set " + key +
                "=...: a value cannot contain a newline, carriage return or NUL character");
  }
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw Error(origin + ": expected key=value");
  }
  const std::string key(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  if (!has(key)) throw Error(origin + ": unknown config key '" + key + "'");
  const toml::node& current = node(key);
  if (current.is_table()) throw Error(origin + ": '" + key + "' is a table, not a value");

  // Build a one-key document "a.b.c = value" and overlay it, reusing the type checks.
  std::string doc = key + " = " + value;
  std::string parse_error;
  try {
    (void)toml::parse(doc, origin);
  } catch (const toml::parse_error& e) {
    parse_error = std::string(e.description());
  }
  if (!parse_error.empty() && !current.is_string()) {
    // Not TOML, for a number, boolean or array key: say why ("integer overflow" for one).
    throw Error(origin + ": config key '" + key + "' must be " + type_name(current) + ", got '" +
                value + "' (" + parse_error + ")");
  }
  if (!parse_error.empty() || (current.is_string() && value.find('"') == std::string::npos)) {
    // A bare word such as `--set task=soccer-kick`: treat it as a string.
    std::ostringstream quoted;
    quoted << key << " = " << toml::value<std::string>(value);
    doc = quoted.str();
  }
  overlay_string(doc, origin);
}

bool Config::has(std::string_view key) const {
  return static_cast<bool>(table_.at_path(key));
}

const toml::node& Config::node(std::string_view key) const {
  const toml::node* n = table_.at_path(key).node();
  if (n == nullptr) throw Error("missing config key '" + std::string(key) + "'");
  return *n;
}

std::string Config::origin(std::string_view key) const {
  auto it = origins_.find(key);
  return it == origins_.end() ? std::string("<defaults>") : it->second;
}

void Config::fail(std::string_view key, const std::string& what) const {
  throw Error("config key '" + std::string(key) + "' (from " + origin(key) + ") " + what);
}

int64_t Config::integer(std::string_view key, int64_t min, int64_t max) const {
  const auto& n = node(key);
  if (!n.is_integer()) fail(key, "must be an integer, got " + type_name(n));
  const int64_t v = *n.value<int64_t>();
  if (v < min) fail(key, "= " + std::to_string(v) + " must be at least " + std::to_string(min));
  if (v > max) fail(key, "= " + std::to_string(v) + " must be at most " + std::to_string(max));
  return v;
}

double Config::real(std::string_view key, double min, double max) const {
  const auto& n = node(key);
  if (!n.is_number()) fail(key, "must be a number, got " + type_name(n));
  const double v = *n.value<double>();
  // Shortest round-trip form (1e-08, 0.5), not std::to_string's six decimals ("0.000000").
  const auto show = [](double x) {
    std::ostringstream os;
    os << x;
    return os.str();
  };
  // NaN and inf pass no meaningful range check and surface much later (a non-finite joint
  // target, a loss of inf): refused here, naming the key.
  if (!std::isfinite(v)) fail(key, "= " + show(v) + " is not a finite number");
  if (!(v >= min)) fail(key, "= " + show(v) + " must be at least " + show(min));
  if (!(v <= max)) fail(key, "= " + show(v) + " must be at most " + show(max));
  return v;
}

bool Config::boolean(std::string_view key) const {
  const auto& n = node(key);
  if (!n.is_boolean()) fail(key, "must be true or false, got " + type_name(n));
  return *n.value<bool>();
}

std::string Config::string(std::string_view key) const {
  const auto& n = node(key);
  if (!n.is_string()) fail(key, "must be a string, got " + type_name(n));
  return *n.value<std::string>();
}

std::string Config::choice(std::string_view key, const std::vector<std::string>& allowed) const {
  const std::string v = string(key);
  std::string list;
  for (const auto& a : allowed) {
    if (a == v) return v;
    list += (list.empty() ? "" : ", ") + a;
  }
  fail(key, "= '" + v + "' is not one of: " + list);
}

std::vector<double> Config::reals(std::string_view key) const {
  const auto& n = node(key);
  const auto* arr = n.as_array();
  if (arr == nullptr) fail(key, "must be an array of numbers, got " + type_name(n));
  std::vector<double> out;
  for (const auto& e : *arr) {
    if (!e.is_number()) fail(key, "must contain only numbers");
    const double v = *e.value<double>();
    if (!std::isfinite(v)) {
      std::ostringstream os;
      os << "entry " << out.size() + 1 << " = " << v << " is not a finite number";
      fail(key, os.str());
    }
    out.push_back(v);
  }
  return out;
}

std::vector<int64_t> Config::integers(std::string_view key, int64_t min, int64_t max) const {
  const auto& n = node(key);
  const auto* arr = n.as_array();
  if (arr == nullptr) fail(key, "must be an array of integers, got " + type_name(n));
  std::vector<int64_t> out;
  for (const auto& e : *arr) {
    if (!e.is_integer()) fail(key, "must contain only integers");
    const int64_t v = *e.value<int64_t>();
    const std::string entry = "entry " + std::to_string(out.size() + 1) + " = " + std::to_string(v);
    if (v < min) fail(key, entry + ": entries must be at least " + std::to_string(min));
    if (v > max) fail(key, entry + ": entries must be at most " + std::to_string(max));
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Config::table_keys(std::string_view key) const {
  const auto* t = node(key).as_table();
  if (t == nullptr) fail(key, "must be a table");
  std::vector<std::string> out;
  for (auto&& [k, v] : *t) out.emplace_back(k.str());
  return out;
}

std::string Config::value_text(std::string_view key) const {
  std::ostringstream os;
  os << table_.at_path(key);
  return os.str();
}

std::string Config::to_toml() const {
  std::ostringstream os;
  os << table_ << "\n";
  return os.str();
}

}  // namespace ogmp
