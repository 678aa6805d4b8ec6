#include "viewer/scene_geometry.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <LinearMath/btConvexHullComputer.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "engine/collision_shapes.hpp"

namespace ogmp::viewer {
namespace {

using nlohmann::json;

// A bone's radius (m): thin enough not to hide the collision shapes beside it.
constexpr double kBoneRadius = 0.018;
// A leaf body without geometry (a hand, an end effector) is drawn as a sphere of this radius.
constexpr double kLeafRadius = 0.03;

json vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

json pose_of(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return {{"position", vec(t.translation())}, {"quat", {q.w(), q.x(), q.y(), q.z()}}};
}

// The convex hull of a mesh's simplified hull points as triangles (vertices + index triples),
// so the page needs no hull code of its own.
json hull_mesh(const std::vector<Eigen::Vector3d>& points) {
  std::vector<btScalar> coords;
  for (const auto& p : points) {
    coords.push_back(btScalar(p.x()));
    coords.push_back(btScalar(p.y()));
    coords.push_back(btScalar(p.z()));
  }
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * sizeof(btScalar), int(points.size()), 0, 0);
  json vertices = json::array(), triangles = json::array();
  for (int i = 0; i < hull.vertices.size(); ++i) {
    const btVector3& v = hull.vertices[i];
    vertices.push_back({v.x(), v.y(), v.z()});
  }
  for (int f = 0; f < hull.faces.size(); ++f) {
    // Each face is a loop of edges; fan it into triangles from its first vertex.
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const int a = first->getSourceVertex();
    const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
    for (; e->getTargetVertex() != a; e = e->getNextEdgeOfFace()) {
      triangles.push_back({a, e->getSourceVertex(), e->getTargetVertex()});
    }
  }
  return {{"vertices", vertices}, {"triangles", triangles}};
}

json shape_json(const engine::CollisionShape& s) {
  json j = {{"pose", pose_of(s.pose)}, {"link", s.link}};
  switch (s.type) {
    case engine::ShapeType::kBox:
      j["type"] = "box";
      j["size"] = vec(s.box_size);
      break;
    case engine::ShapeType::kCylinder:
      j["type"] = "cylinder";
      j["radius"] = s.radius;
      j["length"] = s.length;
      break;
    case engine::ShapeType::kSphere:
      j["type"] = "sphere";
      j["radius"] = s.radius;
      break;
    case engine::ShapeType::kMesh:
      j["type"] = "hull";
      j["mesh"] = s.mesh_file;
      j.update(hull_mesh(s.hull_points));
      break;
  }
  return j;
}

// A cylinder (its axis is z, as URDF's) from the body frame's origin to `end`.
json bone(const Eigen::Vector3d& end) {
  const double length = end.norm();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = 0.5 * end;
  pose.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), end / length).toRotationMatrix();
  return {{"type", "cylinder"},
          {"radius", kBoneRadius},
          {"length", length},
          {"pose", pose_of(pose)},
          {"bone", true}};
}

}  // namespace

json pose_json(const engine::FramePose& p) {
  return {{"position", {p.position.x(), p.position.y(), p.position.z()}},
          {"quat", {p.quat[0], p.quat[1], p.quat[2], p.quat[3]}}};
}

json robot_geometry(const engine::RobotModel& robot) {
  const auto& bodies = robot.urdf.bodies;
  json out = json::array();
  for (size_t b = 0; b < bodies.size(); ++b) {
    json shapes = json::array();
    for (const auto& s : bodies[b].shapes) shapes.push_back(shape_json(s));
    if (bodies[b].shapes.empty()) {
      for (const auto& child : bodies) {
        if (child.parent == int(b) && child.joint_origin.translation().norm() > 1e-6) {
          shapes.push_back(bone(child.joint_origin.translation()));
        }
      }
      if (shapes.empty()) {
        shapes.push_back({{"type", "sphere"},
                          {"radius", kLeafRadius},
                          {"pose", pose_of(Eigen::Isometry3d::Identity())},
                          {"bone", true}});
      }
    }
    out.push_back({{"name", bodies[b].name},
                   {"parent", bodies[b].parent},
                   {"links", bodies[b].links},
                   {"shapes", shapes}});
  }
  return {{"name", robot.name}, {"urdf", robot.urdf.name}, {"bodies", out}};
}

json object_geometry(const engine::ObjectSpec* object) {
  if (!object) return nullptr;
  json shapes = json::array();
  for (const auto& s : object->urdf.bodies[0].shapes) shapes.push_back(shape_json(s));
  return {{"name", object->name}, {"shapes", shapes}};
}

json terrain_geometry(const engine::TerrainSpec& terrain, const engine::WorldPool& pool) {
  json pieces = json::array();
  for (const engine::TerrainPiece& piece : pool.shapes().terrain()) {
    const btTransform& t = piece.pose;
    const btQuaternion q = t.getRotation();
    const btVector3& o = t.getOrigin();
    json j = {
        {"pose", {{"position", {o.x(), o.y(), o.z()}}, {"quat", {q.w(), q.x(), q.y(), q.z()}}}}};
    if (const auto* plane = dynamic_cast<const btStaticPlaneShape*>(piece.shape)) {
      const btVector3& n = plane->getPlaneNormal();
      j["type"] = "plane";
      j["normal"] = {n.x(), n.y(), n.z()};
      j["offset"] = plane->getPlaneConstant();
    } else if (const auto* box = dynamic_cast<const btBoxShape*>(piece.shape)) {
      const btVector3 h = box->getHalfExtentsWithMargin();
      j["type"] = "box";
      j["size"] = {2 * h.x(), 2 * h.y(), 2 * h.z()};
    } else {
      continue;  // the engine builds no other terrain shape
    }
    pieces.push_back(j);
  }
  json out = {{"name", terrain.name},
              {"type", terrain.type == engine::TerrainType::kSlope ? "slope" : "plane"},
              {"pieces", pieces}};
  if (terrain.type == engine::TerrainType::kSlope) {
    out["slope"] = {{"angle", terrain.slope_angle},
                    {"start", terrain.slope_start},
                    {"length", terrain.slope_length},
                    {"width", terrain.slope_width},
                    {"plateau_length", terrain.plateau_length}};
  }
  return out;
}

}  // namespace ogmp::viewer
