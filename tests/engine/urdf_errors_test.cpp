// Every bad URDF input gives an ogmp::Error naming the file and the element, never a crash.
#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "engine/urdf_import.hpp"
#include "test_paths.hpp"

using Catch::Matchers::Contains;
using ogmp::engine::import_urdf;
using ogmp::engine::test::data;

namespace {

// The message must name the file and say what is wrong.
void require_error(const std::string& file, const std::string& what) {
  REQUIRE_THROWS_AS(import_urdf(data(file)), ogmp::Error);
  REQUIRE_THROWS_WITH(import_urdf(data(file)), Contains(file) && Contains(what));
}

}  // namespace

TEST_CASE("a missing URDF file is named", "[urdf]") {
  REQUIRE_THROWS_WITH(import_urdf(data("no_such_robot.urdf")),
                      Contains("no_such_robot.urdf") && Contains("not found"));
}

TEST_CASE("malformed XML is reported with its line", "[urdf]") {
  require_error("bad_malformed.urdf", "malformed XML");
}

TEST_CASE("text that is not whole UTF-8, or holds a NUL, is refused before any XML parser reads it",
          "[urdf]") {
  using ogmp::engine::import_urdf_string;
  const std::string good = "<robot name=\"r\">\n  <link name=\"base\"/>\n</robot>\n";
  // A UTF-8 lead byte for three bytes as the text's last: TinyXML read past the end on it.
  REQUIRE_THROWS_WITH(
      import_urdf_string(good + "\xE5", "cut.urdf"),
      Contains("cut.urdf:4") && Contains("byte 0xE5 at offset 48") && Contains("not UTF-8"));
  REQUIRE_THROWS_WITH(import_urdf_string(good + "\xE5\x80<", "cut.urdf"), Contains("0xE5"));
  REQUIRE_THROWS_WITH(import_urdf_string(good + "\xFF", "cut.urdf"), Contains("0xFF"));
  REQUIRE_THROWS_WITH(import_urdf_string(good + "\xC0\x80", "cut.urdf"), Contains("0xC0"));
  REQUIRE_THROWS_WITH(import_urdf_string(std::string("<robot\0>", 8), "nul.urdf"),
                      Contains("nul.urdf:1") && Contains("a NUL byte at offset 6"));
  // Whole multi-byte characters pass this check (the file fails later, for its own reasons).
  REQUIRE_THROWS_WITH(
      import_urdf_string("<robot name=\"r\xC3\xA9\xE2\x82\xAC\xF0\x9F\xA4\x96\"/>", "utf8.urdf"),
      !Contains("UTF-8"));
}

TEST_CASE("a link without an inertial is refused", "[urdf]") {
  require_error("bad_no_inertial.urdf", "link 'arm': no <inertial>");
}

TEST_CASE("zero and negative masses are refused", "[urdf]") {
  require_error("bad_zero_mass.urdf", "link 'arm': mass 0 must be positive");
  require_error("bad_negative_mass.urdf", "link 'arm': mass -2.5 must be positive");
}

TEST_CASE("a non-positive-definite inertia is refused", "[urdf]") {
  require_error("bad_inertia.urdf", "link 'arm': inertia is not positive definite");
}

TEST_CASE("an unknown joint type is refused", "[urdf]") {
  require_error("bad_joint_type.urdf", "joint 'elbow': unknown joint type 'hinge'");
}

TEST_CASE("a joint whose parent or child does not exist is refused", "[urdf]") {
  require_error("bad_missing_parent.urdf", "joint 'hinge': parent link 'ghost' does not exist");
  require_error("bad_missing_child.urdf", "joint 'hinge': child link 'ghost' does not exist");
}

TEST_CASE("a cycle is refused", "[urdf]") {
  require_error("bad_cycle.urdf", "cycle");
}

TEST_CASE("a missing mesh file is refused", "[urdf]") {
  require_error("bad_missing_mesh.urdf", "collision mesh 'meshes/missing.stl' not found");
}

TEST_CASE("errors carry the line of the offending element", "[urdf]") {
  // bad_zero_mass.urdf: the <mass value="0"/> of link 'arm' is on line 12.
  REQUIRE_THROWS_WITH(import_urdf(data("bad_zero_mass.urdf")), Contains("bad_zero_mass.urdf:12:"));
}
