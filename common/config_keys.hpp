#pragma once
// Key checks for TOML files that are their own schema (the robot, object and terrain files):
// nothing overlays them, so without a check a misspelt optional key would be ignored and a
// missing one would be reported without its file.
#include <string>
#include <string_view>
#include <vector>

#include "common/config.hpp"

namespace ogmp {

// Refuses a key of `table` ("" for the top level) that neither `required` nor `optional`
// lists ("FILE: unknown key 'armture' in [actuators.hip] (allowed: ...)"), then a `required`
// key it lacks ("FILE: missing key 'tau_max'").
void check_keys(const Config& config, const std::string& file, std::string_view table,
                const std::vector<std::string>& required,
                const std::vector<std::string>& optional = {});

}  // namespace ogmp
