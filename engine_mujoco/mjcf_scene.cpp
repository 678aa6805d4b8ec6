#include "engine_mujoco/mjcf_scene.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/files.hpp"

namespace ogmp::engine_mujoco {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

// Does the subtree of `body` hold a joint named `joint`?
bool holds_joint(const TiXmlElement* body, const std::string& joint) {
  for (const TiXmlElement* c = body->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = c->ValueStr();
    const char* name = c->Attribute("name");
    if (tag == "joint" && name && joint == name) return true;
    if (tag == "body" && holds_joint(c, joint)) return true;
  }
  return false;
}

// Every geom of the robot collides only through the explicit pairs (no self-collision, as the
// Bullet pool); returns their names, naming the unnamed ones.
void collect_robot_geoms(TiXmlElement* body, std::vector<std::string>& names) {
  for (TiXmlElement* c = body->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = c->ValueStr();
    if (tag == "geom") {
      if (!c->Attribute("name"))
        c->SetAttribute("name", "ogmp_robot_" + std::to_string(names.size()));
      c->SetAttribute("contype", "0");
      c->SetAttribute("conaffinity", "0");
      names.emplace_back(c->Attribute("name"));
    } else if (tag == "body") {
      collect_robot_geoms(c, names);
    }
  }
}

TiXmlElement* child(TiXmlElement* parent, const char* tag) {
  TiXmlElement* e = parent->FirstChildElement(tag);
  if (e) return e;
  return parent->LinkEndChild(new TiXmlElement(tag))->ToElement();
}

TiXmlElement* add(TiXmlElement* parent, const char* tag) {
  return parent->LinkEndChild(new TiXmlElement(tag))->ToElement();
}

struct PairMaterial {
  double friction = 0, restitution = 0, margin = 0;
};

void add_pair(TiXmlElement* contact, const std::string& a, const std::string& b,
              const PairMaterial& mat, double dt) {
  TiXmlElement* p = add(contact, "pair");
  p->SetAttribute("geom1", a);
  p->SetAttribute("geom2", b);
  p->SetAttribute("condim", "3");
  p->SetAttribute("friction", num(mat.friction) + " " + num(mat.friction) + " 0.005 0.0001 0.0001");
  // Soft contact: MuJoCo's default time constant, critically damped where nothing bounces; a
  // bouncing pair gets its damping ratio from the restitution and a time constant of 4 dt (at
  // 0.02 s = 2.4 dt an underdamped contact gains energy at 120 Hz: a resting ball jumps).
  const double timeconst = mat.restitution > 0 ? std::max(0.02, 4 * dt) : 0.02;
  p->SetAttribute("solref",
                  num(timeconst) + " " + num(damping_ratio_for_restitution(mat.restitution)));
  if (mat.margin > 0) {  // reported (within margin), but only active once touching (gap)
    p->SetAttribute("margin", num(mat.margin));
    p->SetAttribute("gap", num(mat.margin));
  }
}

}  // namespace

std::filesystem::path robot_mjcf_path(const std::string& robot) {
  return asset_dir().parent_path() / "bench" / "mujoco" / (robot + ".xml");
}

double damping_ratio_for_restitution(double e) {
  if (!(e > 0)) return 1.0;
  const double l = std::log(std::min(e, 0.95));  // an undamped contact never settles
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

std::string mjcf_scene(const std::filesystem::path& robot_mjcf, const engine::SceneSpec& scene) {
  const std::string where = "MuJoCo scene: '" + robot_mjcf.string() + "'";
  if (!std::filesystem::exists(robot_mjcf))
    throw Error(where + " does not exist: robot '" + scene.robot->name +
                "' has no MJCF model for MuJoCo physics (the bench's models are in bench/mujoco/)");
  const std::string text = read_file(robot_mjcf);
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) {
    throw Error(where + ": line " + std::to_string(doc.ErrorRow()) + ": " + doc.ErrorDesc());
  }
  TiXmlElement* root = doc.RootElement();
  if (!root || root->ValueStr() != "mujoco") throw Error(where + ": the root is not <mujoco>");
  const engine::RobotModel& robot = *scene.robot;

  TiXmlElement* option = child(root, "option");
  option->SetAttribute("timestep", num(scene.physics_dt));
  option->SetAttribute("gravity", vec(scene.gravity));
  while (TiXmlElement* size = root->FirstChildElement("size")) root->RemoveChild(size);
  // Room for every contact within the reporting margin (two soles on the ground alone make 8,
  // 4 constraint rows each) and the joint limits; mjData holds njmax^2 doubles, so no more.
  TiXmlElement* size = add(root, "size");
  size->SetAttribute("nconmax", "100");
  size->SetAttribute("njmax", "300");
  while (TiXmlElement* c = root->FirstChildElement("contact")) root->RemoveChild(c);

  TiXmlElement* world = root->FirstChildElement("worldbody");
  if (!world) throw Error(where + ": no <worldbody>");
  // Keep the robot (the body holding its first joint), drop every other body and geom.
  const std::string first_joint = robot.joint_names.empty() ? "" : robot.joint_names[0];
  TiXmlElement* robot_body = nullptr;
  for (TiXmlElement* c = world->FirstChildElement(); c;) {
    TiXmlElement* next = c->NextSiblingElement();
    const std::string tag = c->ValueStr();
    if (tag == "body" && !robot_body && holds_joint(c, first_joint)) {
      robot_body = c;
    } else if (tag == "body" || tag == "geom") {
      world->RemoveChild(c);
    }
    c = next;
  }
  if (!robot_body) throw Error(where + ": no body holds the robot's joint '" + first_joint + "'");
  std::vector<std::string> robot_geoms;
  collect_robot_geoms(robot_body, robot_geoms);

  if (scene.terrain.type != engine::TerrainType::kPlane)
    throw Error("MuJoCo scene: terrain '" + scene.terrain.name +
                "' is not modelled in MuJoCo (a flat ground plane only)");
  TiXmlElement* ground = add(world, "geom");
  ground->SetAttribute("name", kGroundGeom);
  ground->SetAttribute("type", "plane");
  ground->SetAttribute("size", "0 0 1");
  ground->SetAttribute("contype", "0");
  ground->SetAttribute("conaffinity", "0");

  std::vector<std::string> object_geoms;
  if (scene.object) {
    const engine::ObjectSpec& spec = *scene.object;
    const engine::Body& b = spec.urdf.bodies.at(0);
    TiXmlElement* body = add(world, "body");
    body->SetAttribute("name", kObjectBody);
    body->SetAttribute("pos", vec(spec.default_position));
    add(body, "freejoint")->SetAttribute("name", kObjectBody);
    TiXmlElement* inertial = add(body, "inertial");
    inertial->SetAttribute("pos", vec(b.inertial_frame.translation()));
    inertial->SetAttribute("quat", quat(b.inertial_frame.linear()));
    inertial->SetAttribute("mass", num(b.mass));
    inertial->SetAttribute("diaginertia", vec(b.principal_inertia));
    for (const engine::CollisionShape& s : b.shapes) {
      TiXmlElement* g = add(body, "geom");
      g->SetAttribute("name", "ogmp_object_" + std::to_string(object_geoms.size()));
      g->SetAttribute("pos", vec(s.pose.translation()));
      g->SetAttribute("quat", quat(s.pose.linear()));
      g->SetAttribute("contype", "0");
      g->SetAttribute("conaffinity", "0");
      switch (s.type) {
        case engine::ShapeType::kSphere:
          g->SetAttribute("type", "sphere");
          g->SetAttribute("size", num(s.radius));
          break;
        case engine::ShapeType::kBox:
          g->SetAttribute("type", "box");
          g->SetAttribute("size", vec(0.5 * s.box_size));
          break;
        case engine::ShapeType::kCylinder:
          g->SetAttribute("type", "cylinder");
          g->SetAttribute("size", num(s.radius) + " " + num(0.5 * s.length));
          break;
        default:
          throw Error("MuJoCo scene: object '" + spec.name + "' has a " +
                      engine::shape_type_name(s.type) +
                      " collider, which MuJoCo physics does not model here (box, sphere, "
                      "cylinder)");
      }
      object_geoms.push_back(g->Attribute("name"));
    }
    if (object_geoms.empty())
      throw Error("MuJoCo scene: object '" + spec.name + "' has no collider");
  }

  // Bullet's combined materials: the average of the two bodies' (engine/bullet_globals.cpp).
  const double dt = scene.physics_dt;
  const double ground_mu = scene.terrain.friction, ground_e = scene.terrain.restitution;
  TiXmlElement* contact = add(root, "contact");
  for (const std::string& g : robot_geoms) {
    add_pair(contact, g, kGroundGeom,
             {0.5 * (robot.friction + ground_mu), 0.5 * ground_e, kTouchDistance}, dt);
  }
  if (scene.object) {
    const engine::ObjectSpec& spec = *scene.object;
    for (const std::string& o : object_geoms) {
      for (const std::string& g : robot_geoms)
        add_pair(contact, o, g,
                 {0.5 * (robot.friction + spec.friction), 0.5 * spec.restitution, kTouchDistance},
                 dt);
      add_pair(contact, o, kGroundGeom,
               {0.5 * (spec.friction + ground_mu), 0.5 * (spec.restitution + ground_e), 0}, dt);
    }
  }
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

}  // namespace ogmp::engine_mujoco
