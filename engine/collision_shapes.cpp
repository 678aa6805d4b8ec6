#include "engine/collision_shapes.hpp"

#include <BulletCollision/CollisionShapes/btEmptyShape.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>

namespace ogmp::engine {
namespace {

// Bullet keeps box and cylinder margins inside the shape, but a margin larger than half the
// thinnest extent (e.g. a 12 mm sole) would invert it; convex hulls add theirs outside.
constexpr double kMaxMargin = 0.004;
btScalar inner_margin(double smallest_half_extent) {
  return btScalar(std::min(kMaxMargin, 0.25 * smallest_half_extent));
}

std::unique_ptr<btCollisionShape> make_primitive(const CollisionShape& s) {
  switch (s.type) {
    case ShapeType::kBox: {
      const Eigen::Vector3d h = 0.5 * s.box_size;
      auto box = std::make_unique<btBoxShape>(
          btVector3(btScalar(h.x()), btScalar(h.y()), btScalar(h.z())));
      box->setMargin(inner_margin(h.minCoeff()));
      return box;
    }
    case ShapeType::kCylinder: {  // URDF cylinders run along their z axis
      auto cyl = std::make_unique<btCylinderShapeZ>(
          btVector3(btScalar(s.radius), btScalar(s.radius), btScalar(0.5 * s.length)));
      cyl->setMargin(inner_margin(std::min(s.radius, 0.5 * s.length)));
      return cyl;
    }
    case ShapeType::kSphere:
      return std::make_unique<btSphereShape>(btScalar(s.radius));
    case ShapeType::kMesh: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Eigen::Vector3d& p : s.hull_points) {
        hull->addPoint(btVector3(btScalar(p.x()), btScalar(p.y()), btScalar(p.z())), false);
      }
      hull->recalcLocalAabb();
      hull->setMargin(btScalar(0.001));
      return hull;
    }
  }
  return nullptr;
}

}  // namespace

btTransform to_bt(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& R = t.linear();
  btMatrix3x3 basis(btScalar(R(0, 0)), btScalar(R(0, 1)), btScalar(R(0, 2)), btScalar(R(1, 0)),
                    btScalar(R(1, 1)), btScalar(R(1, 2)), btScalar(R(2, 0)), btScalar(R(2, 1)),
                    btScalar(R(2, 2)));
  const Eigen::Vector3d& p = t.translation();
  return btTransform(basis, btVector3(btScalar(p.x()), btScalar(p.y()), btScalar(p.z())));
}

SceneShapes::SceneShapes(const SceneSpec& scene) {
  for (const Body& body : scene.robot->urdf.bodies) robot_bodies_.push_back(body_shape(body));
  if (scene.object) object_ = body_shape(scene.object->urdf.bodies[0]);
  placeholder_ = keep(std::make_unique<btEmptyShape>());

  terrain_.push_back({keep(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0)),
                      btTransform::getIdentity()});
  const TerrainSpec& t = scene.terrain;
  if (t.type == TerrainType::kSlope) {
    // The ramp: a slab whose top face rises from (start, 0, 0) at the slope angle.
    const double thickness = 0.2, c = std::cos(t.slope_angle), s = std::sin(t.slope_angle);
    const Eigen::Vector3d top_mid(t.slope_start + 0.5 * t.slope_length * c, 0,
                                  0.5 * t.slope_length * s);
    const Eigen::Vector3d normal(-s, 0, c);
    Eigen::Isometry3d ramp = Eigen::Isometry3d::Identity();
    ramp.translation() = top_mid - 0.5 * thickness * normal;
    ramp.linear() = Eigen::AngleAxisd(-t.slope_angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
    terrain_.push_back({keep(std::make_unique<btBoxShape>(btVector3(btScalar(0.5 * t.slope_length),
                                                                    btScalar(0.5 * t.slope_width),
                                                                    btScalar(0.5 * thickness)))),
                        to_bt(ramp)});
    if (t.plateau_length > 0) {
      const double height = t.slope_length * s, x0 = t.slope_start + t.slope_length * c;
      Eigen::Isometry3d plateau = Eigen::Isometry3d::Identity();
      plateau.translation() = Eigen::Vector3d(x0 + 0.5 * t.plateau_length, 0, 0.5 * height);
      terrain_.push_back({keep(std::make_unique<btBoxShape>(
                              btVector3(btScalar(0.5 * t.plateau_length),
                                        btScalar(0.5 * t.slope_width), btScalar(0.5 * height)))),
                          to_bt(plateau)});
    }
  }
}

SceneShapes::~SceneShapes() = default;

btCollisionShape* SceneShapes::keep(std::unique_ptr<btCollisionShape> shape) {
  owned_.push_back(std::move(shape));
  return owned_.back().get();
}

// Bullet places a body's collider at its COM principal frame, so every child is re-expressed
// from the body (link) frame into that frame. One shape at the COM frame needs no compound.
btCollisionShape* SceneShapes::body_shape(const Body& body) {
  if (body.shapes.empty()) return nullptr;
  const Eigen::Isometry3d com_from_body = body.inertial_frame.inverse();
  if (body.shapes.size() == 1 &&
      (com_from_body * body.shapes[0].pose).isApprox(Eigen::Isometry3d::Identity(), 1e-9)) {
    return keep(make_primitive(body.shapes[0]));
  }
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false,
                                                    static_cast<int>(body.shapes.size()));
  for (const CollisionShape& s : body.shapes) {
    btCollisionShape* child = keep(make_primitive(s));
    compound->addChildShape(to_bt(com_from_body * s.pose), child);
  }
  return keep(std::move(compound));
}

}  // namespace ogmp::engine
