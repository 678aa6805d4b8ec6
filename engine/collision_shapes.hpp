#pragma once
// Bullet collision shapes for a scene. Shapes are never modified while worlds step, so one set
// is built per pool and shared read-only by every world (4096 worlds, one copy of each hull).
#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "engine/scene.hpp"

class btCollisionShape;

namespace ogmp::engine {

btTransform to_bt(const Eigen::Isometry3d& t);

// One static piece of terrain: a shape and where it sits in the world.
struct TerrainPiece {
  btCollisionShape* shape;
  btTransform pose;
};

class SceneShapes {
 public:
  explicit SceneShapes(const SceneSpec& scene);
  ~SceneShapes();
  SceneShapes(const SceneShapes&) = delete;
  SceneShapes& operator=(const SceneShapes&) = delete;

  // The shape of robot body b in its COM (principal) frame; nullptr if it does not collide.
  btCollisionShape* robot_body(int b) const { return robot_bodies_[b]; }
  btCollisionShape* object() const { return object_; }  // nullptr: no object
  // An empty shape for colliders that exist only to anchor joint-limit constraints.
  btCollisionShape* placeholder() const { return placeholder_; }
  const std::vector<TerrainPiece>& terrain() const { return terrain_; }

 private:
  btCollisionShape* body_shape(const Body& body);
  btCollisionShape* keep(std::unique_ptr<btCollisionShape> shape);

  std::vector<std::unique_ptr<btCollisionShape>> owned_;
  std::vector<btCollisionShape*> robot_bodies_;
  btCollisionShape* object_ = nullptr;
  btCollisionShape* placeholder_ = nullptr;
  std::vector<TerrainPiece> terrain_;
};

}  // namespace ogmp::engine
