#include "engine/urdf_model.hpp"

#include "common/error.hpp"

namespace ogmp::engine {

const char* joint_type_name(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFixed:
      return "fixed";
  }
  return "?";
}

const char* shape_type_name(ShapeType type) {
  switch (type) {
    case ShapeType::kBox:
      return "box";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kSphere:
      return "sphere";
    case ShapeType::kMesh:
      return "mesh";
  }
  return "?";
}

double UrdfModel::total_mass() const {
  double mass = 0;
  for (const UrdfLink& l : links) mass += l.mass;
  return mass;
}

int UrdfModel::body_of_link(const std::string& link) const {
  for (size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].link_frames.count(link)) return static_cast<int>(b);
  }
  throw Error(file + ": no link named '" + link + "'");
}

int UrdfModel::actuated_index(const std::string& joint) const {
  for (int j = 0; j < dof(); ++j) {
    if (actuated(j).name == joint) return j;
  }
  return -1;
}

}  // namespace ogmp::engine
