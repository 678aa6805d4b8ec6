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

// Limits that keep every reader of a URDF (TinyXML's recursive parser, the fixed-joint merge)
// far from the end of the stack. Real robots nest elements 5 deep and chain a few tens of links.
constexpr int kMaxXmlDepth = 100;   // nested XML elements, <robot> counted
constexpr int kMaxTreeDepth = 500;  // links on the path from the root to any link, root counted

// Throws ogmp::Error for: XML nested deeper than kMaxXmlDepth (checked on the raw text before
// any recursive parser runs), malformed XML, no <robot> root, unnamed or duplicate
// links/joints, a link without <inertial> or with non-positive mass, a non-positive-definite
// inertia, an unknown or unsupported joint type, a revolute/prismatic joint without <limit>, a
// joint whose parent or child link does not exist, a link with two parents, a cycle, a
// kinematic tree deeper than kMaxTreeDepth, a missing mesh file or a mesh path that is a
// directory, FIFO or other non-file.
// Every attribute urdfdom reads as a number (origins, inertia, geometry sizes, mesh scale,
// axis, limits, dynamics, colours, ...) must be written as exactly the expected count of
// finite numbers: urdfdom would drop the element or default the value ("nan", "1,5" read as 1,
// a missing <box size>), so each of those is an error naming the element and attribute.
UrdfOutline validate_urdf(const std::string& xml, const std::filesystem::path& file);

// Resolves a <mesh filename>: "package://pkg/rest" and relative names are looked up next to the
// URDF (rest, then ../rest); "file://" names are absolute. Returns the first candidate that
// exists, whatever it is (a directory too: the caller says so); empty if none exists.
std::filesystem::path resolve_mesh_path(const std::filesystem::path& urdf_file,
                                        const std::string& filename);

}  // namespace ogmp::engine
