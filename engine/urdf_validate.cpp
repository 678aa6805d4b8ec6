#include "engine/urdf_validate.hpp"

#include <tinyxml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/file_checks.hpp"

namespace ogmp::engine {
namespace {

// One whitespace-separated token as a finite number, the whole token consumed ("1,5", "nan",
// "inf", "1e999" and "" are not numbers here; urdfdom would default or drop them).
bool parse_finite(const std::string& token, double& out) {
  if (token.empty()) return false;
  char* end = nullptr;
  out = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && std::isfinite(out);
}

std::vector<std::string> split_whitespace(const std::string& text) {
  std::vector<std::string> tokens;
  std::istringstream in(text);
  for (std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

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

  // TinyXML reads a UTF-8 sequence by the length its first byte announces, so a sequence cut
  // short by the end of the text makes it read past the end (a fuzzer found it); and it stops at
  // a NUL byte, ignoring what follows. So the text must be whole UTF-8 without NULs first.
  void check_text(const std::string& xml) const {
    int line = 1;
    const size_t n = xml.size();
    for (size_t i = 0; i < n;) {
      const auto b = static_cast<unsigned char>(xml[i]);
      if (b == '\n') ++line;
      if (b == 0) fail(line, "a NUL byte at offset " + std::to_string(i) + " (not a text file?)");
      size_t len = 1;
      if (b >= 0x80) {
        len = b >= 0xC2 && b <= 0xDF   ? 2
              : b >= 0xE0 && b <= 0xEF ? 3
              : b >= 0xF0 && b <= 0xF4 ? 4
                                       : 0;
        bool whole = len != 0 && i + len <= n;
        for (size_t k = 1; whole && k < len; ++k)
          whole = (static_cast<unsigned char>(xml[i + k]) & 0xC0) == 0x80;
        if (!whole) {
          std::ostringstream m;
          m << "not UTF-8 text: byte 0x" << std::hex << std::uppercase << int(b) << std::dec
            << " at offset " << i << " starts no whole UTF-8 character";
          fail(line, m.str());
        }
      }
      i += len;
    }
  }

  // The nesting depth of the raw text, measured without recursion before TinyXML (which
  // recurses once per nested element) sees it. Comments, CDATA, processing instructions and
  // declarations do not nest; quoted attribute values may hold '>'.
  void check_depth(const std::string& xml) const {
    int depth = 0, line = 1;
    size_t i = 0;
    const size_t n = xml.size();
    auto skip_past = [&](const char* terminator) {
      const size_t at = xml.find(terminator, i);
      const size_t stop = at == std::string::npos ? n : at + std::strlen(terminator);
      line += static_cast<int>(std::count(xml.begin() + static_cast<std::ptrdiff_t>(i),
                                          xml.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
      i = stop;
    };
    while (i < n) {
      if (xml[i] != '<') {
        if (xml[i] == '\n') ++line;
        ++i;
        continue;
      }
      if (xml.compare(i, 4, "<!--") == 0) {
        skip_past("-->");
      } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
        skip_past("]]>");
      } else if (xml.compare(i, 2, "<?") == 0) {
        skip_past("?>");
      } else if (xml.compare(i, 2, "<!") == 0) {
        skip_past(">");
      } else if (xml.compare(i, 2, "</") == 0) {
        depth = std::max(0, depth - 1);
        skip_past(">");
      } else {
        const int tag_line = line;
        char quote = 0;
        size_t j = i + 1;
        for (; j < n; ++j) {
          if (xml[j] == '\n') ++line;
          if (quote) {
            if (xml[j] == quote) quote = 0;
          } else if (xml[j] == '"' || xml[j] == '\'') {
            quote = xml[j];
          } else if (xml[j] == '>') {
            break;
          }
        }
        const bool self_closing = j < n && xml[j - 1] == '/';
        i = j + 1;
        if (!self_closing && ++depth > kMaxXmlDepth) {
          fail(tag_line,
               "XML elements nested more than " + std::to_string(kMaxXmlDepth) +
                   " deep (a URDF needs about 5; the limit keeps the parser's recursion bounded)");
        }
      }
    }
  }

  // `count` finite numbers in attribute `attribute` of `e`; `what` names the element's owner.
  std::vector<double> numbers(const TiXmlElement* e, const char* attribute, size_t count,
                              const std::string& what) const {
    const char* text = e->Attribute(attribute);
    if (text == nullptr) fail(e->Row(), what + ": <" + e->Value() + "> has no '" + attribute + "'");
    const std::vector<std::string> tokens = split_whitespace(text);
    std::vector<double> out(tokens.size());
    bool ok = tokens.size() == count;
    for (size_t k = 0; ok && k < tokens.size(); ++k) ok = parse_finite(tokens[k], out[k]);
    if (!ok) {
      const std::string expected =
          count == 1 ? "a finite number" : std::to_string(count) + " finite numbers";
      fail(e->Row(),
           what + ": <" + e->Value() + " " + attribute + "=\"" + text + "\"> is not " + expected);
    }
    return out;
  }

  // A required numeric attribute.
  double number(const TiXmlElement* e, const char* attribute, const std::string& what) const {
    return numbers(e, attribute, 1, what)[0];
  }
  // An optional one: checked where present.
  void optional_numbers(const TiXmlElement* e, const char* attribute, size_t count,
                        const std::string& what) const {
    if (e->Attribute(attribute) != nullptr) numbers(e, attribute, count, what);
  }
  void positive(const TiXmlElement* e, const char* attribute, const std::string& what) const {
    if (!(number(e, attribute, what) > 0)) {
      fail(e->Row(), what + ": <" + e->Value() + " " + attribute + "=\"" + e->Attribute(attribute) +
                         "\"> must be positive");
    }
  }

  // <origin xyz="x y z" rpy="r p y">: both optional (zero), three finite numbers each.
  void check_origin(const TiXmlElement* parent, const std::string& what) const {
    for (const TiXmlElement* o = parent->FirstChildElement("origin"); o;
         o = o->NextSiblingElement("origin")) {
      optional_numbers(o, "xyz", 3, what);
      optional_numbers(o, "rpy", 3, what);
    }
  }

  void check_material(const TiXmlElement* parent, const std::string& what) const {
    for (const TiXmlElement* m = parent->FirstChildElement("material"); m;
         m = m->NextSiblingElement("material")) {
      for (const TiXmlElement* c = m->FirstChildElement("color"); c;
           c = c->NextSiblingElement("color")) {
        numbers(c, "rgba", 4, what);
      }
    }
  }

  void check_inertial(const TiXmlElement* link, const std::string& name) const {
    const std::string what = "link '" + name + "'";
    const TiXmlElement* inertial = link->FirstChildElement("inertial");
    if (inertial == nullptr) {
      fail(link->Row(), what + ": no <inertial> (every link needs a positive mass and inertia)");
    }
    check_origin(inertial, what + " <inertial>");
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

  // One <geometry>: its first child element is the shape (urdfdom reads only that one).
  void check_geometry(const TiXmlElement* geometry, const std::string& what, bool collision) const {
    const TiXmlElement* shape = geometry->FirstChildElement();
    if (shape == nullptr) fail(geometry->Row(), what + ": <geometry> has no shape");
    const std::string type = shape->Value();
    if (type == "box") {
      const std::vector<double> size = numbers(shape, "size", 3, what);
      if (!(std::min({size[0], size[1], size[2]}) > 0)) {
        fail(shape->Row(),
             what + ": <box size=\"" + shape->Attribute("size") + "\"> must be positive");
      }
    } else if (type == "sphere") {
      positive(shape, "radius", what);
    } else if (type == "cylinder") {
      positive(shape, "radius", what);
      positive(shape, "length", what);
    } else if (type == "mesh") {
      optional_numbers(shape, "scale", 3, what);
      const char* filename = shape->Attribute("filename");
      if (filename == nullptr) fail(shape->Row(), what + ": <mesh> has no 'filename'");
      if (!collision) return;  // visual meshes are never opened
      const std::filesystem::path path = resolve_mesh_path(file_, filename);
      if (path.empty()) fail(shape->Row(), what + ": collision mesh '" + filename + "' not found");
      const std::string kind = file_kind(path);
      if (kind != "a regular file") {
        fail(shape->Row(), what + ": collision mesh '" + filename + "' (" + path.string() +
                               ") is " + kind + ", not a mesh file");
      }
    } else {
      fail(shape->Row(),
           what + ": unknown geometry <" + type + "> (expected box, cylinder, sphere or mesh)");
    }
  }

  void check_shapes(const TiXmlElement* link, const std::string& name) const {
    const std::string what = "link '" + name + "'";
    for (const char* tag : {"collision", "visual"}) {
      const bool collision = std::string(tag) == "collision";
      for (const TiXmlElement* c = link->FirstChildElement(tag); c;
           c = c->NextSiblingElement(tag)) {
        const std::string in = what + " <" + tag + ">";
        check_origin(c, in);
        if (!collision) check_material(c, in);
        const TiXmlElement* geometry = c->FirstChildElement("geometry");
        if (geometry == nullptr) fail(c->Row(), what + ": <" + tag + "> has no <geometry>");
        check_geometry(geometry, what, collision);
      }
    }
  }

  // The numeric parts of a joint besides its type and links.
  void check_joint_numbers(const TiXmlElement* j, const std::string& what,
                           const std::string& type) const {
    check_origin(j, what);
    if (const TiXmlElement* axis = j->FirstChildElement("axis"))
      optional_numbers(axis, "xyz", 3, what);
    if (const TiXmlElement* limit = j->FirstChildElement("limit")) {
      for (const char* a : {"lower", "upper"}) optional_numbers(limit, a, 1, what);
      // urdfdom refuses a <limit> without effort or velocity; both are bounds, so not negative.
      for (const char* a : {"effort", "velocity"}) {
        if (number(limit, a, what) < 0) {
          fail(limit->Row(),
               what + ": <limit " + a + "=\"" + limit->Attribute(a) + "\"> must not be negative");
        }
      }
    } else if (type == "revolute" || type == "prismatic") {
      fail(j->Row(), what + ": a " + type + " joint needs <limit>");
    }
    if (const TiXmlElement* dynamics = j->FirstChildElement("dynamics")) {
      for (const char* a : {"damping", "friction"}) {
        if (dynamics->Attribute(a) != nullptr && number(dynamics, a, what) < 0) {
          fail(dynamics->Row(), what + ": <dynamics " + a + "=\"" + dynamics->Attribute(a) +
                                    "\"> must not be negative");
        }
      }
    }
    if (const TiXmlElement* safety = j->FirstChildElement("safety_controller")) {
      for (const char* a : {"soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity"})
        optional_numbers(safety, a, 1, what);
    }
    if (const TiXmlElement* calibration = j->FirstChildElement("calibration")) {
      for (const char* a : {"rising", "falling"}) optional_numbers(calibration, a, 1, what);
    }
    if (const TiXmlElement* mimic = j->FirstChildElement("mimic")) {
      for (const char* a : {"multiplier", "offset"}) optional_numbers(mimic, a, 1, what);
    }
  }

 private:
  std::string file_;
};

}  // namespace

std::filesystem::path resolve_mesh_path(const std::filesystem::path& urdf_file,
                                        const std::string& filename) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto exists = [&](const fs::path& p) { return fs::exists(p, ec); };
  std::string rest = filename;
  const std::string package = "package://", file_scheme = "file://";
  if (rest.rfind(file_scheme, 0) == 0) {
    const fs::path p = rest.substr(file_scheme.size());
    return exists(p) ? p : fs::path();
  }
  if (rest.rfind(package, 0) == 0) {
    rest = rest.substr(package.size());
    const size_t slash = rest.find('/');
    rest = slash == std::string::npos ? rest : rest.substr(slash + 1);
  }
  if (fs::path(rest).is_absolute()) return exists(rest) ? fs::path(rest) : fs::path();
  const fs::path dir = urdf_file.parent_path();
  for (const fs::path& candidate : {dir / rest, dir / ".." / rest}) {
    if (exists(candidate)) return candidate;
  }
  return {};
}

UrdfOutline validate_urdf(const std::string& xml, const std::filesystem::path& file) {
  Validator v(file);
  v.check_text(xml);
  v.check_depth(xml);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    v.fail(doc.ErrorRow(), std::string("malformed XML: ") + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) v.fail(0, "no <robot> root element");
  v.check_material(robot, "robot material");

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
    v.check_shapes(l, name);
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
    v.check_joint_numbers(j, what, t);
    if (t == "revolute" || t == "prismatic") {
      const TiXmlElement* limit = j->FirstChildElement("limit");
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
  // Depth first without recursion, with each link's depth (the root is 1).
  std::set<std::string> reached;
  std::vector<std::pair<std::string, int>> stack = {{roots[0], 1}};
  while (!stack.empty()) {
    const auto [l, depth] = stack.back();
    stack.pop_back();
    reached.insert(l);
    if (depth > kMaxTreeDepth) {
      v.fail(outline.line["link:" + l],
             "link '" + l + "' is " + std::to_string(depth) + " links from the root '" + roots[0] +
                 "', more than the " + std::to_string(kMaxTreeDepth) + " supported");
    }
    for (const std::string& c : children[l]) stack.emplace_back(c, depth + 1);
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
