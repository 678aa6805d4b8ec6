#pragma once
// Finding the npm package `three` that the set-up installs into the build folder
// (tools/bootstrap.sh: npm install --prefix build/viewer three@0.187), to inline it into
// replay pages. Nothing of three.js is in the repository.
#include <filesystem>
#include <string>

namespace ogmp::viewer {

// The modules a replay page imports, read from the package.
struct ThreeJs {
  std::filesystem::path dir;  // the package folder (holds package.json)
  std::string version;
  std::string core;            // build/three.core.js
  std::string module;          // build/three.module.js (re-exports three.core.js)
  std::string orbit_controls;  // examples/jsm/controls/OrbitControls.js
};

// The package folder: $OGMP_THREE_DIR if set, else the build folder's viewer/node_modules/three.
std::filesystem::path three_js_dir();

// Reads the package; throws ogmp::Error saying how to install it if it or npm is missing.
ThreeJs load_three_js();

}  // namespace ogmp::viewer
