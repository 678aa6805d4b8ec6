#pragma once
// Where the engine tests find their data and the repository's assets.
#include <string>

namespace ogmp::engine::test {

inline std::string data(const std::string& file) {
  return std::string(OGMP_SOURCE_DIR) + "/tests/engine/data/" + file;
}
inline std::string robot_urdf(const std::string& robot) {
  return std::string(OGMP_SOURCE_DIR) + "/assets/robots/" + robot + ".urdf";
}

}  // namespace ogmp::engine::test
