#pragma once
// The kinematic tree read from a URDF, after fixed joints are merged: immutable once built
// (the "model" half of MuJoCo's model/data split; per-env state lives in the WorldPool).
//
// Frames: every body's frame is the URDF frame of its top link (the one whose parent joint is
// movable, or the root). Bullet simulates each body in its principal-inertia frame at the
// COM; `inertial_frame` maps one to the other.
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace ogmp::engine {

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };
const char* joint_type_name(JointType type);

enum class ShapeType { kBox, kCylinder, kSphere, kMesh };
const char* shape_type_name(ShapeType type);

// One collision primitive, placed in its body's frame.
struct CollisionShape {
  ShapeType type = ShapeType::kBox;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // shape frame in body frame
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();      // box: full extents
  double radius = 0;                                       // cylinder, sphere
  double length = 0;                                       // cylinder, along its z axis
  std::vector<Eigen::Vector3d> hull_points;                // mesh: simplified convex hull, scaled
  std::string mesh_file;                                   // mesh: resolved path
  std::string link;                                        // the URDF link it was declared in
};

// A link as written in the URDF (before merging).
struct UrdfLink {
  std::string name;
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, link-frame axes
  int num_collisions = 0;
};

// A joint as written in the URDF.
struct UrdfJoint {
  std::string name;
  JointType type = JointType::kFixed;
  std::string parent, child;                                 // link names
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in parent frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // unit, in the joint (child) frame
  double lower = 0, upper = 0;                               // position limits (rad or m)
  bool has_limits = false;                                   // false for continuous
  double effort = 0;                                         // N·m or N; 0 = not given
  double velocity = 0;                                       // rad/s or m/s; 0 = not given
  double damping = 0;                                        // <dynamics damping>
  double friction = 0;                                       // <dynamics friction>
};

// A rigid body after fixed joints are merged into their parent.
struct Body {
  std::string name;  // top link's name
  int parent = -1;   // body index; -1 for the base
  int joint = -1;    // movable joint to the parent (index
                     // into UrdfModel::joints); -1 for base
  Eigen::Isometry3d joint_origin = Eigen::Isometry3d::Identity();  // this body's frame in the
                                                                   // parent body's at q = 0
  double mass = 0;
  Eigen::Isometry3d inertial_frame = Eigen::Isometry3d::Identity();  // COM + principal axes
                                                                     // in the body frame
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();       // diagonal in that frame
  std::vector<CollisionShape> shapes;                                // poses in the body frame
  std::vector<std::string> links;                                    // merged links, top link first
  std::map<std::string, Eigen::Isometry3d> link_frames;  // each merged link's frame in body
};

struct UrdfModel {
  std::string name;               // <robot name>
  std::string file;               // the URDF path it came from
  std::vector<UrdfLink> links;    // document order
  std::vector<UrdfJoint> joints;  // document order, fixed ones too
  // Bodies in depth-first order from the root (children in document order of their joints),
  // so a parent always precedes its children. bodies[0] is the base; bodies[j + 1] hangs on
  // actuated joint j.
  std::vector<Body> bodies;
  std::vector<int> actuated_joints;  // indices into joints, body order

  int dof() const { return static_cast<int>(actuated_joints.size()); }
  double total_mass() const;
  const UrdfJoint& actuated(int j) const { return joints[actuated_joints[j]]; }
  // Index of the body a link was merged into; throws ogmp::Error naming the link.
  int body_of_link(const std::string& link) const;
  // Index (in actuated order) of a joint by name; -1 if absent or not actuated.
  int actuated_index(const std::string& joint) const;
};

}  // namespace ogmp::engine
