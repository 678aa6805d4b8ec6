#include "engine/bullet_globals.hpp"

#include <btBulletCollisionCommon.h>

#include <mutex>

namespace ogmp::engine {
namespace {

// The reference (Isaac/PhysX) combines friction and restitution by averaging
// (Isaac's "combine mode average", docs/reference-settings.md); Bullet's default is the product.
btScalar average_friction(const btCollisionObject* a, const btCollisionObject* b) {
  return btScalar(0.5) * (a->getFriction() + b->getFriction());
}
btScalar average_restitution(const btCollisionObject* a, const btCollisionObject* b) {
  return btScalar(0.5) * (a->getRestitution() + b->getRestitution());
}

}  // namespace

void configure_bullet_globals() {
  static std::once_flag once;
  std::call_once(once, [] {
    gCalculateCombinedFrictionCallback = &average_friction;
    gCalculateCombinedRestitutionCallback = &average_restitution;
  });
}

}  // namespace ogmp::engine
