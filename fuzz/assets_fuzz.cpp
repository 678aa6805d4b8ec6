// libFuzzer harness: robot, object and terrain TOML text -> the engine's readers (robot with
// its default and reference actuator profiles, object, terrain), as if the text were a file in
// assets/robots/ or assets/objects/ (so the shipped files' relative URDF names resolve). The
// contract: any input gives a model or an ogmp::Error, never a crash or another exception type.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/config.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/asset_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path robot_file = ogmp::asset_dir() / "robots" / "fuzz.toml";
  static const std::filesystem::path object_file = ogmp::asset_dir() / "objects" / "fuzz.toml";
  ogmp::Config config;
  try {
    config = ogmp::Config::from_string(std::string_view(reinterpret_cast<const char*>(data), size),
                                       robot_file.string());
  } catch (const ogmp::Error&) {
    return 0;
  }
  for (const char* profile : {"default", "reference"}) {
    try {
      (void)ogmp::engine::robot_from_config(config, robot_file, profile);
    } catch (const ogmp::Error&) {
    }
  }
  try {
    (void)ogmp::engine::object_from_config(config, object_file);
  } catch (const ogmp::Error&) {
  }
  try {
    (void)ogmp::engine::terrain_from_config(config, object_file);
  } catch (const ogmp::Error&) {
  }
  return 0;
}
