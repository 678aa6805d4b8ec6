#pragma once
// A light first pass over URDF text that catches every input error we promise a clear message
// for (urdfdom reports some of them only through its console logger, some not at all), and
// that records the document order of links and joints (urdfdom keeps them in name-sorted maps).
//
// Messages name the file, the line and the element: "robot.urdf:12: link 'thigh': ...".
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ogmp::engine {

struct UrdfOutline {
  std::vector<std::string> links;   // document order
  std::vector<std::string> joints;  // document order
  std::map<std::string, int> line;  // "link:NAME" / "joint:NAME" -> line number
};

// Throws ogmp::Error for: malformed XML, no <robot> root, unnamed or duplicate links/joints, a
// link without <inertial> or with non-positive mass, a non-positive-definite inertia, an unknown
// or unsupported joint type, a revolute/prismatic joint without <limit>, a joint whose parent or
// child link does not exist, a link with two parents, a cycle, a missing mesh file.
UrdfOutline validate_urdf(const std::string& xml, const std::filesystem::path& file);

// Resolves a <mesh filename>: "package://pkg/rest" and relative names are looked up next to the
// URDF (rest, then ../rest); "file://" names are absolute. Returns the path; empty if not found.
std::filesystem::path resolve_mesh_path(const std::filesystem::path& urdf_file,
                                        const std::string& filename);

}  // namespace ogmp::engine
