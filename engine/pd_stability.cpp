#include "engine/pd_stability.hpp"

#include <Eigen/Dense>

#include "engine/articulated_response.hpp"
#include "engine/bullet_world.hpp"
#include "engine/world_pool.hpp"

namespace ogmp::engine {

PdStability explicit_pd_stability(const SceneSpec& scene_in, bool fixed_base) {
  SceneSpec scene = scene_in;
  scene.fixed_base = fixed_base;
  scene.joint_offset_range = 0;
  WorldPool pool(scene, 1, 1);  // one world at the default pose, not stepped
  const RobotModel& robot = pool.robot();
  const btMultiBody& mb = pool.env_world(0).robot();
  const int J = robot.num_joints(), n = 6 + mb.getNumDofs();

  ArticulatedResponse response;
  std::vector<double> m;
  response.joint_space_inertia(mb, m);
  const Eigen::MatrixXd M = Eigen::Map<const Eigen::MatrixXd>(m.data(), n, n);  // symmetric
  // The joints' block of M^-1: with a free base, the inverse of the whole M (the base's
  // inertia moves with the joints); pinned, the inverse of the joints' own block.
  const Eigen::MatrixXd minv = fixed_base ? Eigen::MatrixXd(M.bottomRightCorner(J, J).inverse())
                                          : Eigen::MatrixXd(M.inverse().bottomRightCorner(J, J));

  const double dt = scene.physics_dt;
  Eigen::VectorXd g(J);
  for (int j = 0; j < J; ++j) {
    const JointActuator& a = robot.actuators[size_t(j)];
    const double damping = a.kd + a.dynamic_friction + a.damping;
    g(j) = a.kp * dt * dt + 2.0 * damping * dt;
  }
  // M^-1 G x = lambda x has the eigenvalues of the symmetric G^1/2 M^-1 G^1/2.
  const Eigen::VectorXd root = g.cwiseSqrt();
  const Eigen::MatrixXd sym = root.asDiagonal() * minv * root.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sym);

  PdStability out;
  out.joints = robot.joint_names;
  out.lambda = eig.eigenvalues()(J - 1);
  const Eigen::VectorXd y = eig.eigenvectors().col(J - 1);
  out.mode_share.resize(size_t(J));
  out.joint_lambda.resize(size_t(J));
  for (int j = 0; j < J; ++j) {
    out.mode_share[size_t(j)] = y(j) * y(j);
    out.joint_lambda[size_t(j)] = g(j) * minv(j, j);
  }
  return out;
}

}  // namespace ogmp::engine
