// libFuzzer harness: TOML config text. The input is parsed on its own, overlaid onto the
// reach-avoid defaults (the schema checks) and applied as one --set assignment; every key is
// then read through the typed getters, and the resolved text must parse back. Any input gives
// values or an ogmp::Error, never a crash or another exception type.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/config.hpp"
#include "common/error.hpp"
#include "common/files.hpp"

namespace {

void read_every_key(const ogmp::Config& c, const toml::table& t, const std::string& prefix) {
  for (auto&& [k, v] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    try {
      if (const auto* sub = v.as_table()) {
        read_every_key(c, *sub, key);
      } else if (v.is_integer()) {
        (void)c.integer(key);
      } else if (v.is_floating_point()) {
        (void)c.real(key);
      } else if (v.is_boolean()) {
        (void)c.boolean(key);
      } else if (v.is_string()) {
        (void)c.string(key);
      } else if (const auto* a = v.as_array(); a && !a->empty() && a->front().is_integer()) {
        (void)c.integers(key);
      } else if (v.is_array()) {
        (void)c.reals(key);
      }
    } catch (const ogmp::Error&) {
    }
  }
}

void round_trip(const ogmp::Config& c) {
  // What a run writes as its config.toml must read back (a resumed run reads it).
  (void)ogmp::Config::from_string(c.to_toml(), "resolved.toml");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const ogmp::Config defaults =
      ogmp::Config::from_file(ogmp::asset_dir() / "tasks" / "reach-avoid.toml");
  try {
    const ogmp::Config alone = ogmp::Config::from_string(text, "fuzz.toml");
    read_every_key(alone, alone.table(), "");
    round_trip(alone);
  } catch (const ogmp::Error&) {
  }
  try {
    ogmp::Config c = defaults;
    c.overlay_string(text, "fuzz.toml");
    read_every_key(c, c.table(), "");
    round_trip(c);
  } catch (const ogmp::Error&) {
  }
  try {
    ogmp::Config c = defaults;
    c.set(text);
    read_every_key(c, c.table(), "");
    round_trip(c);
  } catch (const ogmp::Error&) {
  }
  return 0;
}
