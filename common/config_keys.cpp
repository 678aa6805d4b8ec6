#include "common/config_keys.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace ogmp {

void check_keys(const Config& config, const std::string& file, std::string_view table,
                const std::vector<std::string>& required,
                const std::vector<std::string>& optional) {
  const std::string prefix = table.empty() ? "" : std::string(table) + ".";
  const toml::table* t = table.empty() ? &config.table() : config.table().at_path(table).as_table();
  if (t == nullptr) throw Error(file + ": missing table [" + std::string(table) + "]");
  auto listed = [](const std::vector<std::string>& keys, std::string_view k) {
    return std::find(keys.begin(), keys.end(), k) != keys.end();
  };
  for (auto&& [k, v] : *t) {
    if (listed(required, k.str()) || listed(optional, k.str())) continue;
    std::string allowed;
    for (const auto* keys : {&required, &optional})
      for (const std::string& a : *keys) allowed += (allowed.empty() ? "" : ", ") + a;
    throw Error(file + ": unknown key '" + prefix + std::string(k.str()) + "'" +
                (table.empty() ? "" : " in [" + std::string(table) + "]") +
                " (allowed: " + allowed + ")");
  }
  for (const std::string& k : required) {
    if (!t->contains(k)) throw Error(file + ": missing key '" + prefix + k + "'");
  }
}

}  // namespace ogmp
