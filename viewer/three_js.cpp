#include "viewer/three_js.hpp"

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/files.hpp"

#ifndef OGMP_THREE_DIR
#define OGMP_THREE_DIR ""
#endif

namespace ogmp::viewer {

std::filesystem::path three_js_dir() {
  if (const char* dir = std::getenv("OGMP_THREE_DIR"); dir && *dir) return dir;
  return OGMP_THREE_DIR;
}

ThreeJs load_three_js() {
  const std::filesystem::path dir = three_js_dir();
  const std::filesystem::path core = dir / "build" / "three.core.js",
                              module = dir / "build" / "three.module.js",
                              orbit = dir / "examples" / "jsm" / "controls" / "OrbitControls.js";
  for (const auto& file : {core, module, orbit}) {
    if (!std::filesystem::is_regular_file(file)) {
      throw Error("three.js is not installed: '" + file.string() +
                  "' is missing. The replay pages inline the npm package `three`; install it with\n"
                  "  apt-get install npm && npm install --prefix " +
                  dir.parent_path().parent_path().string() +
                  " three@0.187\n(tools/bootstrap.sh does this), or point OGMP_THREE_DIR at an "
                  "installed `three` package");
    }
  }
  ThreeJs t;
  t.dir = dir;
  try {
    t.version = nlohmann::json::parse(read_file(dir / "package.json")).value("version", "");
  } catch (const std::exception& e) {
    throw Error("three.js package '" + dir.string() + "': cannot read package.json: " + e.what());
  }
  t.core = read_file(core);
  t.module = read_file(module);
  t.orbit_controls = read_file(orbit);
  return t;
}

}  // namespace ogmp::viewer
