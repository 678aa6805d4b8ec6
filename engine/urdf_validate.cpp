#include "engine/urdf_validate.hpp"

#include <tinyxml.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <set>
#include <sstream>

#include "common/error.hpp"

namespace ogmp::engine {
namespace {

class Validator {
 public:
  explicit Validator(const std::filesystem::path& file) : file_(file.string()) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    std::ostringstream m;
    m << file_;
    if (line > 0) m << ":" << line;
    m << ": " << what;
    throw Error(m.str());
  }

  // A required numeric attribute; `what` names the element for the message.
  double number(const TiXmlElement* e, const char* attribute, const std::string& what) const {
    const char* text = e->Attribute(attribute);
    if (text == nullptr) fail(e->Row(), what + ": <" + e->Value() + "> has no '" + attribute + "'");
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || !std::isfinite(v)) {
      fail(e->Row(), what + ": <" + e->Value() + " " + attribute + "=\"" + text +
                         "\"> is not a finite number");
    }
    return v;
  }

  void check_inertial(const TiXmlElement* link, const std::string& name) const {
    const std::string what = "link '" + name + "'";
    const TiXmlElement* inertial = link->FirstChildElement("inertial");
    if (inertial == nullptr) {
      fail(link->Row(), what + ": no <inertial> (every link needs a positive mass and inertia)");
    }
    const TiXmlElement* mass = inertial->FirstChildElement("mass");
    if (mass == nullptr) fail(inertial->Row(), what + ": <inertial> has no <mass>");
    const double m = number(mass, "value", what);
    if (m <= 0) {
      fail(mass->Row(), what + ": mass " + mass->Attribute("value") + " must be positive");
    }
    const TiXmlElement* inertia = inertial->FirstChildElement("inertia");
    if (inertia == nullptr) fail(inertial->Row(), what + ": <inertial> has no <inertia>");
    Eigen::Matrix3d I;
    I << number(inertia, "ixx", what), number(inertia, "ixy", what), number(inertia, "ixz", what),
        0, number(inertia, "iyy", what), number(inertia, "iyz", what), 0, 0,
        number(inertia, "izz", what);
    I(1, 0) = I(0, 1);
    I(2, 0) = I(0, 2);
    I(2, 1) = I(1, 2);
    const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    if (eig.minCoeff() <= 0) {
      std::ostringstream m;
      m << what << ": inertia is not positive definite (eigenvalues " << eig(0) << ", " << eig(1)
        << ", " << eig(2) << ")";
      fail(inertia->Row(), m.str());
    }
  }

  void check_meshes(const TiXmlElement* link, const std::string& name) const {
    for (const TiXmlElement* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      const TiXmlElement* geometry = c->FirstChildElement("geometry");
      if (geometry == nullptr) fail(c->Row(), "link '" + name + "': <collision> has no <geometry>");
      const TiXmlElement* mesh = geometry->FirstChildElement("mesh");
      if (mesh == nullptr) continue;
      const char* filename = mesh->Attribute("filename");
      if (filename == nullptr) fail(mesh->Row(), "link '" + name + "': <mesh> has no 'filename'");
      if (resolve_mesh_path(file_, filename).empty()) {
        fail(mesh->Row(), "link '" + name + "': collision mesh '" + filename + "' not found");
      }
    }
  }

 private:
  std::string file_;
};

}  // namespace

std::filesystem::path resolve_mesh_path(const std::filesystem::path& urdf_file,
                                        const std::string& filename) {
  namespace fs = std::filesystem;
  std::string rest = filename;
  const std::string package = "package://", file_scheme = "file://";
  if (rest.rfind(file_scheme, 0) == 0) {
    const fs::path p = rest.substr(file_scheme.size());
    return fs::is_regular_file(p) ? p : fs::path();
  }
  if (rest.rfind(package, 0) == 0) {
    rest = rest.substr(package.size());
    const size_t slash = rest.find('/');
    rest = slash == std::string::npos ? rest : rest.substr(slash + 1);
  }
  if (fs::path(rest).is_absolute()) return fs::is_regular_file(rest) ? fs::path(rest) : fs::path();
  const fs::path dir = urdf_file.parent_path();
  for (const fs::path& candidate : {dir / rest, dir / ".." / rest}) {
    if (fs::is_regular_file(candidate)) return candidate;
  }
  return {};
}

UrdfOutline validate_urdf(const std::string& xml, const std::filesystem::path& file) {
  Validator v(file);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    v.fail(doc.ErrorRow(), std::string("malformed XML: ") + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) v.fail(0, "no <robot> root element");

  UrdfOutline outline;
  std::set<std::string> links;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    if (name == nullptr || *name == '\0') v.fail(l->Row(), "<link> without a name");
    if (!links.insert(name).second) v.fail(l->Row(), std::string("duplicate link '") + name + "'");
    outline.links.push_back(name);
    outline.line["link:" + std::string(name)] = l->Row();
    v.check_inertial(l, name);
    v.check_meshes(l, name);
  }
  if (links.empty()) v.fail(robot->Row(), "<robot> has no <link>");

  static const std::set<std::string> kSupported = {"revolute", "continuous", "prismatic", "fixed"};
  static const std::set<std::string> kUnsupported = {"floating", "planar"};
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  std::map<std::string, std::vector<std::string>> children;
  std::set<std::string> joint_names;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name_attr = j->Attribute("name");
    if (name_attr == nullptr || *name_attr == '\0') v.fail(j->Row(), "<joint> without a name");
    const std::string name = name_attr;
    const std::string what = "joint '" + name + "'";
    if (!joint_names.insert(name).second) v.fail(j->Row(), "duplicate " + what);
    const char* type = j->Attribute("type");
    if (type == nullptr) v.fail(j->Row(), what + ": no 'type'");
    if (kUnsupported.count(type)) {
      v.fail(j->Row(), what + ": joint type '" + type +
                           "' is not supported (expected revolute, continuous, prismatic or "
                           "fixed; the base is floating already)");
    }
    if (!kSupported.count(type)) {
      v.fail(j->Row(), what + ": unknown joint type '" + type +
                           "' (expected revolute, continuous, prismatic or fixed)");
    }
    const std::string t = type;
    if (t == "revolute" || t == "prismatic") {
      const TiXmlElement* limit = j->FirstChildElement("limit");
      if (limit == nullptr) v.fail(j->Row(), what + ": a " + t + " joint needs <limit>");
      const double lower = v.number(limit, "lower", what), upper = v.number(limit, "upper", what);
      if (lower > upper) v.fail(limit->Row(), what + ": <limit> lower > upper");
    }
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    if (parent == nullptr || parent->Attribute("link") == nullptr) {
      v.fail(j->Row(), what + ": no <parent link=...>");
    }
    if (child == nullptr || child->Attribute("link") == nullptr) {
      v.fail(j->Row(), what + ": no <child link=...>");
    }
    const std::string p = parent->Attribute("link"), c = child->Attribute("link");
    if (!links.count(p)) v.fail(parent->Row(), what + ": parent link '" + p + "' does not exist");
    if (!links.count(c)) v.fail(child->Row(), what + ": child link '" + c + "' does not exist");
    if (p == c) v.fail(j->Row(), what + ": link '" + p + "' is its own parent (a cycle)");
    if (parent_of.count(c)) {
      v.fail(j->Row(), what + ": link '" + c + "' already has parent '" + parent_of[c] +
                           "' (a link has one parent; two make a cycle or a graph, not a tree)");
    }
    parent_of[c] = p;
    children[p].push_back(c);
    outline.joints.push_back(name);
    outline.line["joint:" + name] = j->Row();
  }

  // Exactly one root, and every link reachable from it; otherwise some links form a cycle.
  std::vector<std::string> roots;
  for (const std::string& l : outline.links) {
    if (!parent_of.count(l)) roots.push_back(l);
  }
  if (roots.empty()) v.fail(robot->Row(), "the joints form a cycle: every link has a parent");
  if (roots.size() > 1) {
    v.fail(outline.line["link:" + roots[1]],
           "more than one root link ('" + roots[0] + "' and '" + roots[1] +
               "'): every link but the root needs a parent joint");
  }
  std::set<std::string> reached;
  std::vector<std::string> stack = {roots[0]};
  while (!stack.empty()) {
    const std::string l = stack.back();
    stack.pop_back();
    reached.insert(l);
    for (const std::string& c : children[l]) stack.push_back(c);
  }
  for (const std::string& l : outline.links) {
    if (!reached.count(l)) {
      v.fail(
          outline.line["link:" + l],
          "link '" + l + "' is part of a cycle (not reachable from the root '" + roots[0] + "')");
    }
  }
  return outline;
}

}  // namespace ogmp::engine
