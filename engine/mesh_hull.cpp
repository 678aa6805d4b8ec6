#include "engine/mesh_hull.hpp"

#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <btBulletCollisionCommon.h>

#include <assimp/Importer.hpp>

#include "common/error.hpp"

namespace ogmp::engine {
namespace {

// Vertices of every mesh under `node`, in the file's root frame.
void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
             std::vector<Eigen::Vector3d>& out) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      out.emplace_back(p.x, p.y, p.z);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(scene, node->mChildren[c], transform, out);
}

}  // namespace

std::vector<Eigen::Vector3d> load_convex_hull(const std::filesystem::path& mesh,
                                              const Eigen::Vector3d& scale,
                                              const std::string& context) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(mesh.string(), aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw Error(context + ": cannot read mesh '" + mesh.string() +
                "': " + importer.GetErrorString());
  }
  std::vector<Eigen::Vector3d> points;
  collect(scene, scene->mRootNode, aiMatrix4x4(), points);
  if (points.size() < 4) {
    throw Error(context + ": mesh '" + mesh.string() + "' has fewer than 4 vertices");
  }
  btConvexHullShape full;
  full.setMargin(0);  // so the sampled support points are the true surface, not inflated
  for (const Eigen::Vector3d& p : points) {
    full.addPoint(btVector3(btScalar(p.x() * scale.x()), btScalar(p.y() * scale.y()),
                            btScalar(p.z() * scale.z())),
                  false);
  }
  full.recalcLocalAabb();
  // btShapeHull samples the support map in 42 directions: at most 42 hull vertices.
  btShapeHull simplified(&full);
  simplified.buildHull(full.getMargin());
  std::vector<Eigen::Vector3d> hull;
  hull.reserve(simplified.numVertices());
  for (int i = 0; i < simplified.numVertices(); ++i) {
    const btVector3& p = simplified.getVertexPointer()[i];
    hull.emplace_back(p.x(), p.y(), p.z());
  }
  return hull;
}

}  // namespace ogmp::engine
