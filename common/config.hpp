#pragma once
// TOML configuration with a schema taken from the defaults file.
//
// Every default lives in an assets/ TOML file; that file is also the schema: a user's
// --config file or --set override may only name keys the defaults define, with a compatible
// type. Each value remembers where it came from, so an error names the file or flag.
#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace ogmp {

class Config {
 public:
  Config() = default;

  // Loads the defaults (and schema). Throws ogmp::Error naming the file on any problem.
  // A file may start from another: `base = "other.toml"` (relative to the file's folder) loads
  // that file first and lays this one over it; this file may change the base's values (same
  // type) and add keys of its own. The resolved table holds every key and no `base`.
  static Config from_file(const std::filesystem::path& file);
  // Parses TOML text; `origin` names it in messages.
  static Config from_string(std::string_view text, const std::string& origin);

  // Overlays a user file: only keys present in the defaults are accepted.
  void overlay_file(const std::filesystem::path& file);
  void overlay_string(std::string_view text, const std::string& origin);
  // Applies "dotted.key=value"; value is TOML (1, 2.5, true, "s", [1, 2]) or a bare string.
  // A value holding a newline, carriage return or NUL is refused (it would inject keys).
  void set(std::string_view assignment);
  // Same, with `origin` (e.g. "--envs") named in later messages instead of the assignment.
  void set(std::string_view assignment, const std::string& origin);

  bool has(std::string_view key) const;
  int64_t integer(std::string_view key, int64_t min = std::numeric_limits<int64_t>::min(),
                  int64_t max = std::numeric_limits<int64_t>::max()) const;
  // Refuses nan and inf whatever the bounds.
  double real(std::string_view key, double min = -std::numeric_limits<double>::infinity(),
              double max = std::numeric_limits<double>::infinity()) const;
  bool boolean(std::string_view key) const;
  std::string string(std::string_view key) const;
  // A string that must be one of `allowed`.
  std::string choice(std::string_view key, const std::vector<std::string>& allowed) const;
  // Numbers are refused when not finite (nan, inf), naming the key and its origin.
  std::vector<double> reals(std::string_view key) const;
  // Integer lists hold sizes, counts and ranks that readers keep in an int: entries beyond
  // int's range are refused rather than truncated.
  std::vector<int64_t> integers(std::string_view key,
                                int64_t min = std::numeric_limits<int32_t>::min(),
                                int64_t max = std::numeric_limits<int32_t>::max()) const;
  // Names of the sub-tables of a table (e.g. the robots a task defines).
  std::vector<std::string> table_keys(std::string_view key) const;

  // Where a key's value came from: a file path or "--set key=value".
  std::string origin(std::string_view key) const;
  // The resolved configuration as TOML text (written into every run directory).
  std::string to_toml() const;
  // One key's value as TOML writes it (e.g. "[ 0.4, 0.4, 0.2 ]"), for messages and records.
  std::string value_text(std::string_view key) const;
  const toml::table& table() const { return table_; }

 private:
  const toml::node& node(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  // Schema rule: with allow_new_keys false, `user` may only name keys `into` already has.
  void overlay_table(const toml::table& user, toml::table& into, const std::string& prefix,
                     const std::string& origin, bool allow_new_keys = false);
  static Config from_file_with_bases(const std::filesystem::path& file,
                                     std::vector<std::filesystem::path>& chain);
  void record_origins(const toml::table& t, const std::string& prefix, const std::string& origin);

  toml::table table_;
  std::map<std::string, std::string, std::less<>> origins_;
};

}  // namespace ogmp
