#include "engine/filtered_broadphase.hpp"

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>

namespace ogmp::engine {
namespace {

// As btHashedOverlappingPairCache::needsBroadphaseCollision without a filter callback.
bool may_collide(const btBroadphaseProxy* a, const btBroadphaseProxy* b) {
  return (a->m_collisionFilterGroup & b->m_collisionFilterMask) != 0 &&
         (b->m_collisionFilterGroup & a->m_collisionFilterMask) != 0;
}

}  // namespace

void FilteredBroadphase::calculateOverlappingPairs(btDispatcher* dispatcher) {
  if (m_pairCache->getOverlapFilterCallback() != nullptr || m_pairCache->hasDeferredRemoval()) {
    btSimpleBroadphase::calculateOverlappingPairs(dispatcher);
    return;
  }
  if (m_numHandles < 0) return;
  int new_largest_index = -1;
  for (int i = 0; i <= m_LastHandleIndex; ++i) {
    btSimpleBroadphaseProxy* proxy0 = &m_pHandles[i];
    if (proxy0->m_clientObject == nullptr) continue;
    new_largest_index = i;
    for (int j = i + 1; j <= m_LastHandleIndex; ++j) {
      btSimpleBroadphaseProxy* proxy1 = &m_pHandles[j];
      if (proxy1->m_clientObject == nullptr || !may_collide(proxy0, proxy1)) continue;
      if (aabbOverlap(proxy0, proxy1)) {
        if (m_pairCache->findPair(proxy0, proxy1) == nullptr)
          m_pairCache->addOverlappingPair(proxy0, proxy1);
      } else if (m_pairCache->findPair(proxy0, proxy1) != nullptr) {
        m_pairCache->removeOverlappingPair(proxy0, proxy1, dispatcher);
      }
    }
  }
  m_LastHandleIndex = new_largest_index;
}

}  // namespace ogmp::engine
