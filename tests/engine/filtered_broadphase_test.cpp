// FilteredBroadphase against Bullet's btSimpleBroadphase: the same overlapping pairs in the same
// order, step after step, for objects moving through each other under collision filters.
#include "engine/filtered_broadphase.hpp"

#include <BulletCollision/BroadphaseCollision/btSimpleBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

using ogmp::engine::FilteredBroadphase;

namespace {

// Groups and masks as the engine sets them: robot links (not with each other), placeholders
// (group 0, mask 0: never), the object and the terrain.
constexpr int kRobot = 1 << 6, kObject = 1 << 7, kTerrain = 1 << 8;
struct Filter {
  int group, mask;
};
constexpr Filter kFilters[] = {{kRobot, kObject | kTerrain},
                               {0, 0},
                               {kObject, kRobot | kTerrain},
                               {kTerrain, kRobot | kObject}};

struct World {
  explicit World(std::unique_ptr<btBroadphaseInterface> b) : broadphase(std::move(b)) {
    dispatcher = std::make_unique<btCollisionDispatcher>(&config);
    world = std::make_unique<btCollisionWorld>(dispatcher.get(), broadphase.get(), &config);
  }
  ~World() {
    for (auto& o : objects) world->removeCollisionObject(o.get());
  }
  // Pairs as world indices, in the pair cache's order.
  std::vector<std::pair<int, int>> pairs() {
    world->performDiscreteCollisionDetection();
    std::vector<std::pair<int, int>> out;
    const btBroadphasePairArray& a =
        broadphase->getOverlappingPairCache()->getOverlappingPairArray();
    for (int i = 0; i < a.size(); ++i)
      out.emplace_back(
          static_cast<btCollisionObject*>(a[i].m_pProxy0->m_clientObject)->getWorldArrayIndex(),
          static_cast<btCollisionObject*>(a[i].m_pProxy1->m_clientObject)->getWorldArrayIndex());
    return out;
  }
  btDefaultCollisionConfiguration config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btCollisionWorld> world;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
};

}  // namespace

TEST_CASE("the filtered broadphase keeps Bullet's pairs in Bullet's order", "[contact]") {
  btBoxShape box(btVector3(0.2f, 0.2f, 0.2f));
  World bullet(std::make_unique<btSimpleBroadphase>(64));
  World ours(std::make_unique<FilteredBroadphase>(64));
  constexpr int kObjects = 24;
  for (World* w : {&bullet, &ours})
    for (int i = 0; i < kObjects; ++i) {
      auto o = std::make_unique<btCollisionObject>();
      o->setCollisionShape(&box);
      const Filter f = kFilters[i % 4];
      w->world->addCollisionObject(o.get(), f.group, f.mask);
      w->objects.push_back(std::move(o));
    }
  std::uint32_t state = 12345;  // a fixed LCG walk in a 1.5 m cube: pairs form and break
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24);
  };
  size_t most = 0, changes = 0;
  std::vector<std::pair<int, int>> last;
  for (int step = 0; step < 200; ++step) {
    for (int i = 0; i < kObjects; ++i) {
      const btVector3 p(1.5f * next(), 1.5f * next(), 1.5f * next());
      for (World* w : {&bullet, &ours}) w->objects[size_t(i)]->getWorldTransform().setOrigin(p);
    }
    const auto a = bullet.pairs(), b = ours.pairs();
    REQUIRE(a == b);
    most = std::max(most, a.size());
    changes += a != last;
    last = a;
  }
  // The walk exercised adding and removing: pairs existed and the set changed nearly every step.
  CHECK(most > 5);
  CHECK(changes > 150);
}
