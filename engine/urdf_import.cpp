#include "engine/urdf_import.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <mutex>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/file_checks.hpp"
#include "common/files.hpp"
#include "engine/mesh_hull.hpp"
#include "engine/urdf_validate.hpp"

namespace ogmp::engine {
namespace {

// urdfdom reports parse problems only through console_bridge's process-wide logger; collect
// them for our message instead of letting them reach the terminal.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, const std::string& file) {
  static std::mutex logger_mutex;  // the logger is global; parsing happens at load time only
  std::lock_guard<std::mutex> lock(logger_mutex);
  CapturingOutput capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!model) throw Error(file + ": urdfdom could not parse it: " + capture.messages);
  // urdfdom warns and still returns a model when it drops an element or defaults a value;
  // validate_urdf catches the cases we know of, and anything else it reports is refused too.
  if (!capture.messages.empty()) throw Error(file + ": urdfdom: " + capture.messages);
  return model;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return t;
}

UrdfLink convert_link(const urdf::Link& in) {
  UrdfLink link;
  link.name = in.name;
  const urdf::Inertial& inertial = *in.inertial;  // present: validated
  const Eigen::Isometry3d frame = to_isometry(inertial.origin);
  Eigen::Matrix3d I;
  I << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz,
      inertial.ixz, inertial.iyz, inertial.izz;
  link.mass = inertial.mass;
  link.com = frame.translation();
  link.inertia = frame.linear() * I * frame.linear().transpose();  // URDF gives it in the
                                                                   // inertial frame's axes
  link.num_collisions = static_cast<int>(in.collision_array.size());
  return link;
}

UrdfJoint convert_joint(const urdf::Joint& in, const std::string& file, int line) {
  UrdfJoint j;
  j.name = in.name;
  j.parent = in.parent_link_name;
  j.child = in.child_link_name;
  j.origin = to_isometry(in.parent_to_joint_origin_transform);
  switch (in.type) {
    case urdf::Joint::REVOLUTE:
      j.type = JointType::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      j.type = JointType::kContinuous;
      break;
    case urdf::Joint::PRISMATIC:
      j.type = JointType::kPrismatic;
      break;
    case urdf::Joint::FIXED:
      j.type = JointType::kFixed;
      break;
    default:  // validate_urdf rejects the others first
      throw Error(file + ":" + std::to_string(line) + ": joint '" + in.name +
                  "': unsupported type");
  }
  if (j.type != JointType::kFixed) {
    const Eigen::Vector3d axis(in.axis.x, in.axis.y, in.axis.z);
    if (axis.norm() < 1e-9) {
      throw Error(file + ":" + std::to_string(line) + ": joint '" + in.name +
                  "': <axis xyz> must be a non-zero vector");
    }
    j.axis = axis.normalized();
  }
  if (in.limits) {
    j.effort = in.limits->effort;
    j.velocity = in.limits->velocity;
    if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) {
      j.lower = in.limits->lower;
      j.upper = in.limits->upper;
      j.has_limits = true;
    }
  }
  if (in.dynamics) {
    j.damping = in.dynamics->damping;
    j.friction = in.dynamics->friction;
  }
  return j;
}

CollisionShape convert_collision(const urdf::Collision& in, const Eigen::Isometry3d& link_in_body,
                                 const std::string& link, const std::filesystem::path& file) {
  CollisionShape s;
  s.link = link;
  s.pose = link_in_body * to_isometry(in.origin);
  const std::string context = file.string() + ": link '" + link + "'";
  switch (in.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*in.geometry);
      s.type = ShapeType::kBox;
      s.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      if (s.box_size.minCoeff() <= 0) throw Error(context + ": <box size> must be positive");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*in.geometry);
      s.type = ShapeType::kCylinder;
      s.radius = cyl.radius;
      s.length = cyl.length;
      if (s.radius <= 0 || s.length <= 0) {
        throw Error(context + ": <cylinder> radius and length must be positive");
      }
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.type = ShapeType::kSphere;
      s.radius = static_cast<const urdf::Sphere&>(*in.geometry).radius;
      if (s.radius <= 0) throw Error(context + ": <sphere radius> must be positive");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*in.geometry);
      s.type = ShapeType::kMesh;
      const std::filesystem::path path = resolve_mesh_path(file, mesh.filename);
      if (path.empty()) throw Error(context + ": collision mesh '" + mesh.filename + "' not found");
      s.mesh_file = path.string();
      s.hull_points = load_convex_hull(
          path, Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z), context);
      break;
    }
  }
  return s;
}

// Mass, COM and inertia of the links merged into one body, all in the body frame.
struct MassAccumulator {
  struct Part {
    double mass;
    Eigen::Vector3d com;
    Eigen::Matrix3d inertia;  // about its own COM, body-frame axes
  };
  std::vector<Part> parts;

  void add(const UrdfLink& link, const Eigen::Isometry3d& link_in_body) {
    const Eigen::Matrix3d R = link_in_body.linear();
    parts.push_back({link.mass, link_in_body * link.com, R * link.inertia * R.transpose()});
  }

  // Parallel-axis theorem about the combined COM, then diagonalised for Bullet, which takes a
  // diagonal inertia in a principal frame at the COM.
  void finish(Body& body) const {
    double mass = 0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    for (const Part& p : parts) {
      mass += p.mass;
      com += p.mass * p.com;
    }
    com /= mass;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (const Part& p : parts) {
      const Eigen::Vector3d d = p.com - com;
      I += p.inertia + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // keep it a rotation
    body.mass = mass;
    body.principal_inertia = eig.eigenvalues();
    body.inertial_frame = Eigen::Isometry3d::Identity();
    body.inertial_frame.translation() = com;
    body.inertial_frame.linear() = axes;
  }
};

class TreeBuilder {
 public:
  TreeBuilder(UrdfModel& model, const urdf::ModelInterface& urdf, const std::filesystem::path& file)
      : model_(model), urdf_(urdf), file_(file) {
    for (size_t i = 0; i < model.links.size(); ++i) link_index_[model.links[i].name] = int(i);
    for (size_t j = 0; j < model.joints.size(); ++j) {
      child_joints_[model.joints[j].parent].push_back(int(j));
      has_parent_.insert(model.joints[j].child);
    }
  }

  void build() {
    std::string root;
    for (const UrdfLink& l : model_.links) {
      if (!has_parent_.count(l.name)) root = l.name;
    }
    start_body(root, -1, -1, Eigen::Isometry3d::Identity());
    for (size_t b = 0; b < model_.bodies.size(); ++b) {
      accumulators_[b].finish(model_.bodies[b]);
      if (model_.bodies[b].joint >= 0) model_.actuated_joints.push_back(model_.bodies[b].joint);
    }
  }

 private:
  void start_body(const std::string& link, int parent_body, int joint,
                  const Eigen::Isometry3d& joint_origin) {
    Body body;
    body.name = link;
    body.parent = parent_body;
    body.joint = joint;
    body.joint_origin = joint_origin;
    model_.bodies.push_back(std::move(body));
    accumulators_.emplace_back();
    add_link(static_cast<int>(model_.bodies.size()) - 1, link, Eigen::Isometry3d::Identity());
  }

  // Depth first, children in document order: a fixed child joins this body, a movable child
  // starts a new one (after this body, so parents precede children).
  void add_link(int body_index, const std::string& link, const Eigen::Isometry3d& link_in_body) {
    {
      Body& body = model_.bodies[body_index];
      body.links.push_back(link);
      body.link_frames[link] = link_in_body;
      accumulators_[body_index].add(model_.links[link_index_.at(link)], link_in_body);
      for (const urdf::CollisionSharedPtr& c : urdf_.getLink(link)->collision_array) {
        body.shapes.push_back(convert_collision(*c, link_in_body, link, file_));
      }
    }
    for (int j : child_joints_[link]) {
      const UrdfJoint& joint = model_.joints[j];
      if (joint.type == JointType::kFixed) {
        add_link(body_index, joint.child, link_in_body * joint.origin);
      } else {
        // Below merged links the joint origin is relative to a merged link, not the body.
        start_body(joint.child, body_index, j, link_in_body * joint.origin);
      }
    }
  }

  UrdfModel& model_;
  const urdf::ModelInterface& urdf_;
  std::filesystem::path file_;
  std::map<std::string, int> link_index_;
  std::map<std::string, std::vector<int>> child_joints_;
  std::set<std::string> has_parent_;
  std::vector<MassAccumulator> accumulators_;
};

}  // namespace

UrdfModel import_urdf_string(const std::string& xml, const std::filesystem::path& file) {
  const UrdfOutline outline = validate_urdf(xml, file);
  const urdf::ModelInterfaceSharedPtr urdf = parse_with_urdfdom(xml, file.string());

  UrdfModel model;
  model.name = urdf->getName();
  model.file = file.string();
  for (const std::string& name : outline.links)
    model.links.push_back(convert_link(*urdf->getLink(name)));
  for (const std::string& name : outline.joints) {
    model.joints.push_back(
        convert_joint(*urdf->getJoint(name), file.string(), outline.line.at("joint:" + name)));
  }
  TreeBuilder(model, *urdf, file).build();
  return model;
}

UrdfModel import_urdf(const std::filesystem::path& file) {
  const std::string kind = file_kind(file);
  if (kind == "missing") throw Error(file.string() + ": URDF file not found");
  if (kind != "a regular file")
    throw Error(file.string() + ": URDF path is " + kind + ", not a file");
  return import_urdf_string(read_file(file), file);
}

}  // namespace ogmp::engine
