// URDF import: joint types, fixed-joint merging (mass, COM, parallel-axis inertia), inertia
// diagonalisation, collision shapes (primitives and meshes) and body order.
#include "engine/urdf_import.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "test_paths.hpp"

using namespace ogmp::engine;

namespace {

Eigen::Matrix3d inertia_in_body(const Body& b) {
  const Eigen::Matrix3d R = b.inertial_frame.linear();
  return R * b.principal_inertia.asDiagonal() * R.transpose();
}

}  // namespace

TEST_CASE("merge.urdf: joint types, actuated order and bodies", "[urdf]") {
  const UrdfModel m = import_urdf(test::data("merge.urdf"));
  REQUIRE(m.links.size() == 4);
  REQUIRE(m.joints.size() == 3);
  REQUIRE(m.dof() == 2);  // the fixed sensor mount is merged
  CHECK(m.actuated(0).name == "lift");
  CHECK(m.actuated(0).type == JointType::kPrismatic);
  CHECK(m.actuated(0).has_limits);
  CHECK(m.actuated(0).upper == Approx(0.5));
  CHECK(m.actuated(1).name == "wheel_spin");
  CHECK(m.actuated(1).type == JointType::kContinuous);
  CHECK_FALSE(m.actuated(1).has_limits);
  CHECK(m.actuated(1).effort == Approx(5));
  CHECK(m.actuated(1).velocity == Approx(30));
  REQUIRE(m.bodies.size() == 3);
  CHECK(m.bodies[0].links == std::vector<std::string>{"base", "sensor"});
  CHECK(m.body_of_link("sensor") == 0);
  CHECK(m.body_of_link("wheel") == 2);
  CHECK(m.total_mass() == Approx(3.7));
}

TEST_CASE("a fixed child merges by mass, COM and the parallel-axis theorem", "[urdf]") {
  const UrdfModel m = import_urdf(test::data("merge.urdf"));
  const Body& base = m.bodies[0];
  // Sensor frame: (0.1, 0, 0.2), yawed 90 deg; its COM (0.1, 0, 0) lands at (0.1, 0.1, 0.2).
  const Eigen::Vector3d c_base(0, 0, 0), c_sensor(0.1, 0.1, 0.2);
  const double m_base = 2, m_sensor = 1;
  const Eigen::Vector3d com = (m_base * c_base + m_sensor * c_sensor) / 3.0;
  CHECK(base.mass == Approx(3.0));
  CHECK((base.inertial_frame.translation() - com).norm() < 1e-12);

  // Expected inertia about the combined COM, in base axes, written out term by term.
  Eigen::Matrix3d I_sensor_own;  // the sensor's inertia rotated by the 90 deg yaw: x <-> y
  I_sensor_own << 0.02, -0.002, 0, -0.002, 0.01, 0, 0, 0, 0.03;
  auto shift = [](double m, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d expected = Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal().toDenseMatrix() +
                                   shift(m_base, c_base - com) + I_sensor_own +
                                   shift(m_sensor, c_sensor - com);
  CHECK((inertia_in_body(base) - expected).norm() < 1e-12);
}

TEST_CASE("inertias are diagonalised into a right-handed principal frame", "[urdf]") {
  const UrdfModel m = import_urdf(test::data("merge.urdf"));
  for (const Body& b : m.bodies) {
    const Eigen::Matrix3d R = b.inertial_frame.linear();
    CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    CHECK(R.determinant() == Approx(1.0));
    CHECK(b.principal_inertia.minCoeff() > 0);
  }
  // The base's merged inertia has off-diagonal terms; its principal moments are its eigenvalues.
  const Body& base = m.bodies[0];
  const Eigen::Vector3d eig =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia_in_body(base)).eigenvalues();
  CHECK((eig - base.principal_inertia).norm() < 1e-12);
}

TEST_CASE("collision shapes keep their type, size and pose in the body frame", "[urdf]") {
  const UrdfModel m = import_urdf(test::data("merge.urdf"));
  const Body& base = m.bodies[0];
  REQUIRE(base.shapes.size() == 2);
  CHECK(base.shapes[0].type == ShapeType::kBox);
  CHECK((base.shapes[0].box_size - Eigen::Vector3d(0.4, 0.3, 0.2)).norm() < 1e-12);
  CHECK(base.shapes[1].type == ShapeType::kSphere);
  CHECK(base.shapes[1].link == "sensor");
  CHECK((base.shapes[1].pose.translation() - Eigen::Vector3d(0.1, 0, 0.25)).norm() < 1e-12);

  const Body& wheel = m.bodies[2];
  REQUIRE(wheel.shapes.size() == 1);
  CHECK(wheel.shapes[0].type == ShapeType::kCylinder);
  CHECK(wheel.shapes[0].radius == Approx(0.1));
  CHECK(wheel.shapes[0].length == Approx(0.05));
  // rpy (pi/2, 0, 0): the cylinder's z axis points along -y, the wheel's axle.
  CHECK((wheel.shapes[0].pose.linear().col(2) - Eigen::Vector3d(0, -1, 0)).norm() < 1e-9);
}

TEST_CASE("a mesh becomes its convex hull, scaled", "[urdf]") {
  const UrdfModel m = import_urdf(test::data("merge.urdf"));
  const CollisionShape& s = m.bodies[1].shapes.at(0);
  REQUIRE(s.type == ShapeType::kMesh);
  REQUIRE(s.hull_points.size() >= 8);
  REQUIRE(s.hull_points.size() <= 42);
  Eigen::Vector3d lo = s.hull_points[0], hi = s.hull_points[0];
  for (const Eigen::Vector3d& p : s.hull_points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // The unit cube at scale 0.5 spans +-0.25 on every axis.
  CHECK((lo + Eigen::Vector3d::Constant(0.25)).norm() < 1e-6);
  CHECK((hi - Eigen::Vector3d::Constant(0.25)).norm() < 1e-6);
}
