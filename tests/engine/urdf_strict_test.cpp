// Strict URDF reading: every value urdfdom would drop or default (NaN, inf, "1,5", a missing
// size) is an error naming the file, the element and the attribute; nesting and chain depth
// are bounded with a clear error instead of a stack overflow; a mesh path that is a directory
// or a FIFO says what it is.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "engine/urdf_import.hpp"
#include "engine/urdf_validate.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ogmp::engine::import_urdf;
using ogmp::engine::import_urdf_string;

namespace {

// Two links, a revolute joint and one collider of each primitive type: valid as written.
const std::string kGood = R"(<?xml version="1.0"?>
<robot name="strict">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
    <collision><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <collision><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="5"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
</robot>
)";

// kGood with `from` replaced by `to` (which must occur exactly once).
std::string mutate(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  return text.replace(at, from.size(), to);
}

void require_error(const std::string& xml, const std::string& what) {
  REQUIRE_THROWS_AS(import_urdf_string(xml, "strict.urdf"), ogmp::Error);
  REQUIRE_THROWS_WITH(import_urdf_string(xml, "strict.urdf"),
                      Contains("strict.urdf:") && Contains(what));
}

fs::path scratch_dir() {
  return ogmp::test::fresh_dir("urdf_strict");
}

}  // namespace

TEST_CASE("the strict test URDF is valid as written", "[urdf]") {
  const auto model = import_urdf_string(kGood, "strict.urdf");
  CHECK(model.bodies.size() == 2);
  CHECK(model.bodies[0].shapes.size() == 2);
  CHECK(model.bodies[1].shapes.size() == 1);
}

TEST_CASE("an inertial origin that is not three finite numbers is refused", "[urdf]") {
  // urdfdom read xyz="nan" as a body of mass 0 with NaN inertia.
  require_error(
      mutate(R"(<origin xyz="0 0 0.1" rpy="0 0 0"/>)", R"(<origin xyz="nan" rpy="0 0 0"/>)"),
      R"(link 'base' <inertial>: <origin xyz="nan"> is not 3 finite numbers)");
  require_error(
      mutate(R"(<origin xyz="0 0 0.1" rpy="0 0 0"/>)", R"(<origin xyz="0 0 0.1" rpy="0 inf 0"/>)"),
      R"(<origin rpy="0 inf 0"> is not 3 finite numbers)");
  require_error(mutate(R"(<origin xyz="0 0 0.1" rpy="0 0 0"/>)", R"(<origin xyz="0 0"/>)"),
                R"(<origin xyz="0 0"> is not 3 finite numbers)");
}

TEST_CASE("inertia and mass must be whole finite numbers", "[urdf]") {
  // urdfdom read iyy="1,5" as 1.
  require_error(mutate(R"(iyy="0.01")", R"(iyy="1,5")"),
                R"(link 'base': <inertia iyy="1,5"> is not a finite number)");
  require_error(mutate(R"(<mass value="0.5"/>)", R"(<mass value="nan"/>)"),
                R"(link 'arm': <mass value="nan"> is not a finite number)");
  require_error(mutate(R"(<mass value="0.5"/>)", R"(<mass value="1e999"/>)"),
                R"(<mass value="1e999"> is not a finite number)");
  require_error(mutate(R"(izz="0.001")", R"(izz="")"),
                R"(<inertia izz=""> is not a finite number)");
}

TEST_CASE("collision geometry with bad or missing sizes is refused, not dropped", "[urdf]") {
  require_error(mutate(R"(<box size="0.1 0.2 0.3"/>)", R"(<box size="0.1 nan 0.3"/>)"),
                R"(link 'base': <box size="0.1 nan 0.3"> is not 3 finite numbers)");
  require_error(mutate(R"(<box size="0.1 0.2 0.3"/>)", R"(<box/>)"),
                "link 'base': <box> has no 'size'");
  require_error(mutate(R"(<box size="0.1 0.2 0.3"/>)", R"(<box size="0.1 0 0.3"/>)"),
                "must be positive");
  require_error(mutate(R"(<sphere radius="0.04"/>)", R"(<sphere radius="inf"/>)"),
                R"(link 'arm': <sphere radius="inf"> is not a finite number)");
  require_error(mutate(R"(<cylinder radius="0.05" length="0.2"/>)", R"(<cylinder radius="0.05"/>)"),
                "link 'base': <cylinder> has no 'length'");
  require_error(mutate(R"(<cylinder radius="0.05" length="0.2"/>)",
                       R"(<cylinder radius="abc" length="0.2"/>)"),
                R"(<cylinder radius="abc"> is not a finite number)");
  require_error(mutate(R"(<sphere radius="0.04"/>)", R"(<capsule radius="0.04"/>)"),
                "unknown geometry <capsule>");
  require_error(mutate(R"(<geometry><sphere radius="0.04"/></geometry>)", R"(<geometry/>)"),
                "link 'arm': <geometry> has no shape");
}

TEST_CASE("joint numbers urdfdom would default are refused", "[urdf]") {
  require_error(mutate(R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="0 nan 0"/>)"),
                R"(joint 'elbow': <axis xyz="0 nan 0"> is not 3 finite numbers)");
  require_error(
      mutate(R"(<origin xyz="0 0 0.3" rpy="0 0 0"/>)", R"(<origin xyz="0 0 0.3x" rpy="0 0 0"/>)"),
      R"(joint 'elbow': <origin xyz="0 0 0.3x"> is not 3 finite numbers)");
  require_error(mutate(R"(effort="10")", R"(effort="inf")"),
                R"(joint 'elbow': <limit effort="inf"> is not a finite number)");
  require_error(mutate(R"( velocity="5")", ""), "joint 'elbow': <limit> has no 'velocity'");
  require_error(mutate(R"(effort="10")", R"(effort="-10")"),
                R"(<limit effort="-10"> must not be negative)");
  require_error(mutate(R"(upper="1")", R"(upper="1,5")"),
                R"(<limit upper="1,5"> is not a finite number)");
  require_error(mutate(R"(damping="0.1")", R"(damping="nan")"),
                R"(joint 'elbow': <dynamics damping="nan"> is not a finite number)");
}

TEST_CASE("visual elements are held to the same numbers", "[urdf]") {
  require_error(
      mutate(
          "<collision><geometry><sphere",
          R"(<visual><geometry><box size="1 1"/></geometry></visual><collision><geometry><sphere)"),
      R"(link 'arm': <box size="1 1"> is not 3 finite numbers)");
  require_error(
      mutate(
          "<collision><geometry><sphere",
          R"(<visual><geometry><sphere radius="1"/></geometry><material name="m"><color rgba="1 0 0 nan"/></material></visual><collision><geometry><sphere)"),
      R"(<color rgba="1 0 0 nan"> is not 4 finite numbers)");
}

TEST_CASE("XML nested beyond the documented depth is refused without recursion", "[urdf]") {
  // 40 000 nested elements overflowed TinyXML's recursive parser (SIGSEGV).
  std::string deep = "<robot name=\"deep\"><link name=\"a\">";
  for (int i = 0; i < 40000; ++i) deep += "<x>";
  for (int i = 0; i < 40000; ++i) deep += "</x>";
  deep += "</link></robot>";
  require_error(deep, "XML elements nested more than " +
                          std::to_string(ogmp::engine::kMaxXmlDepth) + " deep");
  // Comments and self-closing elements do not count as nesting.
  std::string flat = kGood;
  std::string many;
  for (int i = 0; i < 1000; ++i) many += "<!-- <open> --><empty/>";
  flat.insert(flat.find("<link name=\"arm\">"), many);
  CHECK_NOTHROW(import_urdf_string(flat, "strict.urdf"));
}

TEST_CASE("a kinematic chain beyond the documented depth is refused without recursion", "[urdf]") {
  // A chain of 10 000 fixed links overflowed the stack in the fixed-joint merge.
  const auto chain = [](int links) {
    const std::string inertial =
        R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)";
    std::string xml = "<robot name=\"chain\">\n";
    for (int i = 0; i < links; ++i)
      xml += "<link name=\"l" + std::to_string(i) + "\">" + inertial + "</link>\n";
    for (int i = 1; i < links; ++i) {
      xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"l" +
             std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) + "\"/></joint>\n";
    }
    return xml + "</robot>\n";
  };
  require_error(chain(10000),
                "more than the " + std::to_string(ogmp::engine::kMaxTreeDepth) + " supported");
  // At the limit it loads, merged into one body.
  const auto model = import_urdf_string(chain(ogmp::engine::kMaxTreeDepth), "strict.urdf");
  CHECK(model.bodies.size() == 1);
  CHECK(model.total_mass() == Approx(ogmp::engine::kMaxTreeDepth));
}

TEST_CASE("a mesh path that is a directory or a FIFO says what it is", "[urdf]") {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "meshes" / "folder.stl");
  REQUIRE(mkfifo((dir / "meshes" / "pipe.stl").c_str(), 0600) == 0);
  const auto with_mesh = [](const std::string& name) {
    return mutate(R"(<sphere radius="0.04"/>)", "<mesh filename=\"meshes/" + name + "\"/>");
  };
  const fs::path urdf = dir / "robot.urdf";
  CHECK_THROWS_WITH(import_urdf_string(with_mesh("folder.stl"), urdf),
                    Contains("robot.urdf:") && Contains("collision mesh 'meshes/folder.stl'") &&
                        Contains("is a directory"));
  CHECK_THROWS_WITH(
      import_urdf_string(with_mesh("pipe.stl"), urdf),
      Contains("collision mesh 'meshes/pipe.stl'") && Contains("is a FIFO (named pipe)"));
  CHECK_THROWS_WITH(import_urdf_string(with_mesh("absent.stl"), urdf),
                    Contains("collision mesh 'meshes/absent.stl' not found"));
  // The URDF path itself.
  CHECK_THROWS_WITH(import_urdf(dir), Contains("URDF path is a directory"));
  CHECK_THROWS_WITH(import_urdf(dir / "meshes" / "pipe.stl"), Contains("is a FIFO (named pipe)"));
  fs::remove_all(dir);
}
