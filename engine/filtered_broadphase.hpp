#pragma once
// Bullet's btSimpleBroadphase with the collision filter tested before the pair cache.
//
// btSimpleBroadphase::calculateOverlappingPairs visits every pair of proxies and looks each up
// in the hashed pair cache (findPair) whether or not the pair may collide; a robot's links, which
// never collide with each other, make most of those pairs. A filtered pair never enters the
// cache (addOverlappingPair refuses it), so skipping it before the lookup leaves the cache's
// pairs, their order and so the whole simulation unchanged; only the lookups go. The loop
// otherwise restates Bullet 3.24's (bullet3, src/BulletCollision/BroadphaseCollision/
// btSimpleBroadphase.cpp). Valid while no proxy's filter changes after it is added and no
// overlap filter callback is set; with a callback this defers to Bullet's own loop.
#include <BulletCollision/BroadphaseCollision/btSimpleBroadphase.h>

namespace ogmp::engine {

class FilteredBroadphase : public btSimpleBroadphase {
 public:
  explicit FilteredBroadphase(int max_proxies) : btSimpleBroadphase(max_proxies) {}
  void calculateOverlappingPairs(btDispatcher* dispatcher) override;
};

}  // namespace ogmp::engine
