// libFuzzer harness: URDF text -> import_urdf_string (validation, urdfdom, fixed-joint merge,
// collision shapes). The contract: any input gives a model or an ogmp::Error, never a crash,
// a hang, a sanitizer report or another exception type.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/urdf_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  // Anchored in assets/robots/ so that relative mesh names resolve as a shipped robot's would.
  static const std::filesystem::path file = ogmp::asset_dir() / "robots" / "fuzz.urdf";
  try {
    (void)ogmp::engine::import_urdf_string(xml, file);
  } catch (const ogmp::Error&) {
  }
  return 0;
}
