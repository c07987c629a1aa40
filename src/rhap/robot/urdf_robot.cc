#include "rhap/robot/urdf_robot.h"

#include <yaml-cpp/yaml.h>

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "rhap/core/error.h"
#include "rhap/robot/urdf_pose.h"

namespace rhap::robot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string read_text(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open " + what + " file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---- YAML helpers: every error names the file and the key path ----

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

void check_map_keys(const YAML::Node& node, const std::vector<std::string>& allowed,
                    const std::string& where) {
  check(node.IsMap(), where, "expected a mapping with keys from {" + join(allowed) + "}");
  std::vector<std::string> seen;
  for (const auto& kv : node) {
    check(kv.first.IsScalar(), where, "keys must be plain names (a complex key '? …' is not)");
    const std::string key = kv.first.Scalar();
    check(std::find(seen.begin(), seen.end(), key) == seen.end(), where,
          "key '" + key + "' appears twice");
    seen.push_back(key);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      throw Error(where + ": unknown key '" + key + "' (allowed: " + join(allowed) + ")");
    }
  }
}

double as_double(const YAML::Node& node, const std::string& where) {
  try {
    check(node.IsScalar(), where, "expected a number");
    const double v = node.as<double>();
    check(std::isfinite(v), where, "expected a finite number");
    return v;
  } catch (const YAML::Exception&) {
    throw Error(where + ": expected a number");
  }
}

std::string as_string(const YAML::Node& node, const std::string& where) {
  check(node.IsScalar(), where, "expected a string");
  return node.as<std::string>();
}

std::vector<double> as_numbers(const YAML::Node& node, size_t n, const std::string& where) {
  check(node.IsSequence() && node.size() == n, where,
        "expected a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i) {
    out.push_back(as_double(node[i], where + "[" + std::to_string(i) + "]"));
  }
  return out;
}

const YAML::Node required(const YAML::Node& node, const std::string& key,
                          const std::string& where) {
  const YAML::Node child = node[key];
  if (!child) throw Error(where + ": missing key '" + key + "'");
  return child;
}

using detail::to_pose;

// ---- URDF: the kinematic tree ----

// Throws when the <joint> elements of the URDF text close a loop (a link that is its own
// ancestor). urdfdom links a loop's links into a shared_ptr cycle as it builds the tree, and when
// it then fails on something else (a missing link, no root) it drops that half-built model,
// which is never freed; so loops are refused before urdfdom sees them. Text that is not XML is
// left to urdfdom's message. Depth first from the links that are no joint's child, in name
// order, children in joint-name order (as walk_tree), then from any link left (a loop with no
// root).
void check_no_joint_loop(const std::string& urdf_xml, const std::string& urdf_where) {
  TiXmlDocument doc;
  doc.Parse(urdf_xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (!robot) return;
  std::map<std::string, std::map<std::string, std::string>> children;  // link → joint → child
  std::set<std::string> is_child;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const TiXmlElement* p = j->FirstChildElement("parent");
    const TiXmlElement* c = j->FirstChildElement("child");
    const char* name = j->Attribute("name");
    const char* parent = p ? p->Attribute("link") : nullptr;
    const char* child = c ? c->Attribute("link") : nullptr;
    if (!name || !parent || !child) continue;  // urdfdom names what is missing
    children[parent].emplace(name, child);
    children[child];
    is_child.insert(child);
  }
  std::vector<std::string> starts;
  for (const auto& [link, _] : children)
    if (!is_child.count(link)) starts.push_back(link);
  for (const auto& [link, _] : children)
    if (is_child.count(link)) starts.push_back(link);
  enum class State { kNew, kOnPath, kDone };
  std::map<std::string, State> state;
  for (const std::string& start : starts) {
    if (state[start] != State::kNew) continue;
    // (link, the next of its children to visit)
    using Iter = std::map<std::string, std::string>::const_iterator;
    std::vector<std::pair<std::string, Iter>> path = {{start, children[start].cbegin()}};
    state[start] = State::kOnPath;
    while (!path.empty()) {
      auto& [link, next] = path.back();
      if (next == children[link].cend()) {
        state[link] = State::kDone;
        path.pop_back();
        continue;
      }
      const std::string joint = next->first, child = next->second;
      ++next;
      State& s = state[child];
      if (s == State::kOnPath) {
        throw Error(urdf_where + ": link '" + child +
                    "' is reached a second time (through joint '" + joint +
                    "'): the joints close a kinematic loop; a URDF must be a tree");
      }
      if (s == State::kNew) {
        s = State::kOnPath;
        path.push_back({child, children[child].cbegin()});
      }
    }
  }
}

// The parsed URDF model; throws naming `urdf_where` when urdfdom cannot read it.
urdf::ModelInterfaceSharedPtr parse_urdf_model(const std::string& urdf_xml,
                                               const std::string& urdf_where) {
  check_no_joint_loop(urdf_xml, urdf_where);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(urdf_xml);
  } catch (const std::exception& e) {
    throw Error(urdf_where + ": malformed URDF: " + e.what());
  }
  if (!model || !model->getRoot()) {
    throw Error(urdf_where +
                ": malformed URDF (urdfdom could not parse it; its reason is on stderr)");
  }
  return model;
}

// urdfdom's links hold their children by shared_ptr: a URDF whose joints close a loop (refused
// by walk_tree) is a reference cycle that would never be freed. This guard breaks the links'
// child and parent-joint pointers when parsing ends, by return or by error.
struct UrdfModelGuard {
  const urdf::ModelInterfaceSharedPtr& model;
  ~UrdfModelGuard() {
    if (!model) return;
    for (auto& [name, link] : model->links_) {
      (void)name;
      if (!link) continue;
      link->child_links.clear();
      link->child_joints.clear();
      link->parent_joint.reset();
    }
  }
};

// rhap's kind of a URDF joint inside the tree; floating and planar joints are refused.
UrdfRobot::JointKind joint_kind(const urdf::Joint& j, const std::string& jw) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return UrdfRobot::JointKind::kRevolute;
    case urdf::Joint::PRISMATIC:
      return UrdfRobot::JointKind::kPrismatic;
    case urdf::Joint::FIXED:
      return UrdfRobot::JointKind::kFixed;
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
    default:
      throw Error(jw +
                  ": unsupported joint type (floating/planar/unknown); allowed inside the "
                  "tree: revolute, continuous, prismatic, fixed (a planar base is chosen "
                  "in the sphere YAML with base: {type: planar})");
  }
}

// The links in depth-first order from the root and the joint ↔ child-link maps.
struct UrdfTree {
  std::vector<UrdfRobot::Link> links;
  std::vector<std::string> link_names;
  std::map<std::string, int> joint_link;  // joint name → index of its child link
  std::map<int, std::string> link_joint;  // child link index → joint name
  std::map<int, urdf::JointConstSharedPtr> link_urdf_joint;
};

// Sets L's kind, origin and axis from the URDF joint j above link `index`, and records the joint.
void attach_joint(const urdf::JointConstSharedPtr& j, int index, const std::string& urdf_where,
                  UrdfRobot::Link* L, UrdfTree* tree) {
  const std::string jw = urdf_where + ": joint '" + j->name + "'";
  L->kind = joint_kind(*j, jw);
  L->origin = to_pose(j->parent_to_joint_origin_transform);
  if (L->kind != UrdfRobot::JointKind::kFixed) {
    const Vec3 axis(j->axis.x, j->axis.y, j->axis.z);
    check(axis.allFinite() && axis.norm() > 1e-12, jw, "axis must be non-zero");
    L->axis = axis.normalized();
  }
  tree->joint_link[j->name] = index;
  tree->link_joint[index] = j->name;
  tree->link_urdf_joint[index] = j;
}

// Walks the URDF depth first from the root, siblings in joint-name order; a link reached twice
// (a closed kinematic loop, which urdfdom accepts) is an error.
UrdfTree walk_tree(const urdf::ModelInterface& model, const std::string& urdf_where) {
  UrdfTree tree;
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> stack = {{model.getRoot(), -1}};
  std::set<std::string> seen;
  while (!stack.empty()) {
    auto [link, parent] = stack.back();
    stack.pop_back();
    if (!seen.insert(link->name).second) {
      throw Error(urdf_where + ": link '" + link->name +
                  "' is reached a second time (through joint '" +
                  (link->parent_joint ? link->parent_joint->name : std::string("?")) +
                  "'): the joints close a kinematic loop; a URDF must be a tree");
    }
    const int index = static_cast<int>(tree.links.size());
    UrdfRobot::Link L;
    L.parent = parent;
    if (parent >= 0) attach_joint(link->parent_joint, index, urdf_where, &L, &tree);
    L.chain.push_back(index);
    if (parent >= 0) {
      const auto& pc = tree.links[parent].chain;
      L.chain.insert(L.chain.end(), pc.begin(), pc.end());
    }
    tree.links.push_back(L);
    tree.link_names.push_back(link->name);
    // Push children so that they pop in joint-name order.
    std::vector<urdf::LinkConstSharedPtr> children(link->child_links.begin(),
                                                   link->child_links.end());
    std::sort(children.begin(), children.end(), [](const auto& a, const auto& b) {
      return a->parent_joint->name > b->parent_joint->name;
    });
    for (const auto& c : children) stack.push_back({c, index});
  }
  return tree;
}

// ---- sphere YAML ----

// The sphere YAML document; throws naming `yaml_where` when it is not YAML.
YAML::Node load_sphere_yaml(const std::string& spheres_yaml, const std::string& yaml_where) {
  try {
    return YAML::Load(spheres_yaml);
  } catch (const YAML::Exception& e) {
    throw Error(yaml_where + ": malformed YAML: " + e.what());
  }
}

// The YAML's base: a planar SE(2) base (x, y, θ names and velocity bounds) or a fixed root.
struct BaseSpec {
  BaseType type = BaseType::kVector;
  int dof = 0;
  std::vector<std::string> names;
  std::vector<double> velocity_max = std::vector<double>(3, kInf);
};

// Reads `base: {type, joint_names, velocity_max}`; the default (no key) is a fixed root.
BaseSpec parse_base(const YAML::Node& doc, const std::string& yaml_where) {
  BaseSpec spec;
  if (!doc["base"]) return spec;
  const std::string bw = yaml_where + ": base";
  const YAML::Node base = doc["base"];
  check_map_keys(base, {"type", "joint_names", "velocity_max"}, bw);
  const std::string type = as_string(required(base, "type", bw), bw + ".type");
  if (type == "planar") {
    spec.type = BaseType::kPlanarSE2;
    spec.dof = 3;
    spec.names = {"x", "y", "theta"};
    if (base["joint_names"]) {
      const YAML::Node names = base["joint_names"];
      check(names.IsSequence() && names.size() == 3, bw + ".joint_names",
            "expected a list of 3 names");
      for (int i = 0; i < 3; ++i) {
        spec.names[i] = as_string(names[i], bw + ".joint_names[" + std::to_string(i) + "]");
      }
    }
    if (base["velocity_max"]) {
      spec.velocity_max = as_numbers(base["velocity_max"], 3, bw + ".velocity_max");
    }
  } else if (type == "fixed") {
    check(!base["joint_names"] && !base["velocity_max"], bw,
          "joint_names and velocity_max are for type: planar only");
  } else {
    throw Error(bw + ".type: unknown base type '" + type + "' (allowed: planar, fixed)");
  }
  return spec;
}

// Link indices of the active joints in q order: those listed under `joints`, or by default every
// non-fixed, non-mimic joint in tree order.
std::vector<int> active_joints(const YAML::Node& doc, const UrdfTree& tree,
                               const std::string& urdf_where, const std::string& yaml_where) {
  std::vector<int> active;
  if (!doc["joints"]) {
    for (int li = 1; li < static_cast<int>(tree.links.size()); ++li) {
      if (tree.links[li].kind != UrdfRobot::JointKind::kFixed &&
          !tree.link_urdf_joint.at(li)->mimic) {
        active.push_back(li);
      }
    }
    return active;
  }
  const std::string jw = yaml_where + ": joints";
  const YAML::Node joints = doc["joints"];
  check(joints.IsSequence(), jw, "expected a list of joint names");
  std::set<std::string> seen;
  for (size_t i = 0; i < joints.size(); ++i) {
    const std::string w = jw + "[" + std::to_string(i) + "]";
    const std::string name = as_string(joints[i], w);
    check(seen.insert(name).second, w, "joint '" + name + "' is listed twice");
    const auto it = tree.joint_link.find(name);
    check(it != tree.joint_link.end(), w,
          "unknown joint '" + name + "' (not in " + urdf_where + ")");
    const int li = it->second;
    check(tree.links[li].kind != UrdfRobot::JointKind::kFixed, w, "joint '" + name + "' is fixed");
    check(!tree.link_urdf_joint.at(li)->mimic, w,
          "joint '" + name + "' is a mimic joint; list the joint it mimics instead");
    active.push_back(li);
  }
  return active;
}

// Gives the active joints q indices from base_dof on, then couples each mimic joint to its
// master, v = multiplier·q[master] + offset (held at the offset when the master is not active).
void assign_coordinates(const std::vector<int>& active, int base_dof, const std::string& urdf_where,
                        UrdfTree* tree) {
  for (size_t i = 0; i < active.size(); ++i) {
    tree->links[active[i]].q_index = base_dof + static_cast<int>(i);
  }
  for (int li = 1; li < static_cast<int>(tree->links.size()); ++li) {
    const auto& mimic = tree->link_urdf_joint.at(li)->mimic;
    if (!mimic || tree->links[li].kind == UrdfRobot::JointKind::kFixed) continue;
    const std::string w = urdf_where + ": joint '" + tree->link_joint.at(li) + "'";
    const auto it = tree->joint_link.find(mimic->joint_name);
    check(it != tree->joint_link.end(), w, "mimics unknown joint '" + mimic->joint_name + "'");
    check(!tree->link_urdf_joint.at(it->second)->mimic, w,
          "mimics a mimic joint (chains unsupported)");
    UrdfRobot::Link& L = tree->links[li];
    L.q_index = tree->links[it->second].q_index;
    L.multiplier = mimic->multiplier;
    L.offset = mimic->offset;
  }
}

// Limits over q: the base's velocity bounds, then each active joint's URDF <limit> (position
// bounds except for continuous joints; a velocity of 0 means unbounded), completed and checked.
JointLimits joint_limits(const BaseSpec& base, const std::vector<int>& active, int dof,
                         const UrdfTree& tree, const std::string& urdf_where) {
  JointLimits limits = unbounded_limits(dof);
  for (int i = 0; i < base.dof; ++i) limits.velocity_max[i] = base.velocity_max[i];
  for (size_t i = 0; i < active.size(); ++i) {
    const int qi = base.dof + static_cast<int>(i);
    const auto& j = tree.link_urdf_joint.at(active[i]);
    if (j->limits) {
      if (j->type != urdf::Joint::CONTINUOUS) {
        limits.lower[qi] = j->limits->lower;
        limits.upper[qi] = j->limits->upper;
      }
      if (j->limits->velocity > 0.0) limits.velocity_max[qi] = j->limits->velocity;
    }
  }
  return complete_limits(limits, dof, urdf_where + " limits");
}

// The required `spheres` list of {link, centre, radius}, each on a link of the tree.
std::vector<BodySphere> parse_spheres(const YAML::Node& doc, const UrdfRobot& robot,
                                      const std::string& urdf_where,
                                      const std::string& yaml_where) {
  std::vector<BodySphere> out;
  const std::string sw = yaml_where + ": spheres";
  const YAML::Node spheres = required(doc, "spheres", yaml_where);
  check(spheres.IsSequence(), sw, "expected a list of {link, centre, radius}");
  for (size_t i = 0; i < spheres.size(); ++i) {
    const std::string w = sw + "[" + std::to_string(i) + "]";
    const YAML::Node s = spheres[i];
    check_map_keys(s, {"link", "centre", "radius"}, w);
    const std::string link = as_string(required(s, "link", w), w + ".link");
    const int li = robot.link_index(link);
    check(li >= 0, w + ".link", "unknown link '" + link + "' (not in " + urdf_where + ")");
    const std::vector<double> c = as_numbers(required(s, "centre", w), 3, w + ".centre");
    const double r = as_double(required(s, "radius", w), w + ".radius");
    check(r >= 0.0, w + ".radius", "must be >= 0, got " + std::to_string(r));
    out.push_back(BodySphere{li, Vec3(c[0], c[1], c[2]), r});
  }
  return out;
}

// The cuRobo-style `collision_spheres: {link_name: [{center: [x, y, z], radius: r}, ...]}`, links
// in file order, each link's spheres in list order.
std::vector<BodySphere> parse_curobo_spheres(const YAML::Node& doc, const UrdfRobot& robot,
                                             const std::string& urdf_where,
                                             const std::string& yaml_where) {
  std::vector<BodySphere> out;
  const std::string cw = yaml_where + ": collision_spheres";
  const YAML::Node links = doc["collision_spheres"];
  check(links.IsMap(), cw, "expected a mapping {link_name: [{center: [x, y, z], radius: r}, ...]}");
  std::set<std::string> seen;
  for (const auto& kv : links) {
    check(kv.first.IsScalar(), cw, "keys must be link names");
    const std::string link = kv.first.Scalar();
    const std::string lw = cw + "." + link;
    check(seen.insert(link).second, cw, "link '" + link + "' appears twice");
    const int li = robot.link_index(link);
    check(li >= 0, lw, "unknown link '" + link + "' (not in " + urdf_where + ")");
    const YAML::Node list = kv.second;
    if (list.IsNull()) continue;  // `link:` with nothing: no spheres
    check(list.IsSequence(), lw, "expected a list of {center: [x, y, z], radius: r}");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string w = lw + "[" + std::to_string(i) + "]";
      const YAML::Node s = list[i];
      check_map_keys(s, {"center", "radius"}, w);
      const std::vector<double> c = as_numbers(required(s, "center", w), 3, w + ".center");
      const double r = as_double(required(s, "radius", w), w + ".radius");
      check(r >= 0.0, w + ".radius", "must be >= 0, got " + format_number(r));
      out.push_back(BodySphere{li, Vec3(c[0], c[1], c[2]), r});
    }
  }
  return out;
}

// A planar robot (workspace_dim 2) must keep its spheres, and their motion (∂p_z/∂q = 0), in
// z = 0: checked at q = 0 and at q_i = 0.3·(i + 1) clamped to the limits.
void check_planar_spheres(const UrdfRobot& robot, const std::string& yaml_where) {
  for (int trial = 0; trial < 2; ++trial) {
    VecX q = VecX::Zero(robot.dof());
    for (int i = 0; trial == 1 && i < robot.dof(); ++i) {
      q[i] = std::clamp(0.3 * (i + 1), robot.limits().lower[i], robot.limits().upper[i]);
    }
    std::vector<Vec3> centres;
    std::vector<Mat3X> J;
    robot.sphere_centres(q, &centres, &J);
    for (size_t s = 0; s < centres.size(); ++s) {
      check(std::abs(centres[s].z()) < 1e-9 && J[s].row(2).norm() < 1e-9, yaml_where,
            "workspace_dim 2 but sphere " + std::to_string(s) + " leaves the z = 0 plane");
    }
  }
}

}  // namespace

UrdfRobot UrdfRobot::load(const std::string& urdf_path, const std::string& spheres_yaml_path) {
  return parse(read_text(urdf_path, "URDF"), read_text(spheres_yaml_path, "sphere YAML"), urdf_path,
               spheres_yaml_path);
}

UrdfRobot UrdfRobot::parse(const std::string& urdf_xml, const std::string& spheres_yaml,
                           const std::string& urdf_where, const std::string& yaml_where) {
  const urdf::ModelInterfaceSharedPtr model = parse_urdf_model(urdf_xml, urdf_where);
  const UrdfModelGuard guard{model};
  UrdfRobot robot;
  robot.name_ = model->getName();
  UrdfTree tree = walk_tree(*model, urdf_where);

  const YAML::Node doc = load_sphere_yaml(spheres_yaml, yaml_where);
  // The format is told by the top-level key: `spheres` (rhap) or `collision_spheres` (cuRobo).
  check(doc.IsMap(), yaml_where,
        "expected a mapping with 'spheres' (rhap format) or 'collision_spheres' (cuRobo format)");
  const bool curobo = static_cast<bool>(doc["collision_spheres"]);
  check(!(curobo && doc["spheres"]), yaml_where,
        "has both 'spheres' (rhap format) and 'collision_spheres' (cuRobo format); keep one");
  check(curobo || doc["spheres"], yaml_where,
        "missing key 'spheres' (rhap format) or 'collision_spheres' (cuRobo format)");
  if (curobo) {
    check_map_keys(doc, {"name", "workspace_dim", "base", "joints", "collision_spheres"},
                   yaml_where);
  } else {
    check_map_keys(doc, {"name", "workspace_dim", "base", "joints", "spheres"}, yaml_where);
  }
  if (doc["name"]) robot.name_ = as_string(doc["name"], yaml_where + ": name");
  if (doc["workspace_dim"]) {
    const double wd = as_double(doc["workspace_dim"], yaml_where + ": workspace_dim");
    check(wd == 2.0 || wd == 3.0, yaml_where + ": workspace_dim", "must be 2 or 3");
    robot.workspace_dim_ = static_cast<int>(wd);
  }
  const BaseSpec base = parse_base(doc, yaml_where);
  robot.base_type_ = base.type;
  robot.base_dof_ = base.dof;

  const std::vector<int> active = active_joints(doc, tree, urdf_where, yaml_where);
  robot.dof_ = robot.base_dof_ + static_cast<int>(active.size());
  assign_coordinates(active, robot.base_dof_, urdf_where, &tree);
  robot.joint_names_ = base.names;
  for (const int li : active) robot.joint_names_.push_back(tree.link_urdf_joint.at(li)->name);
  robot.limits_ = joint_limits(base, active, robot.dof_, tree, urdf_where);
  robot.links_ = std::move(tree.links);
  robot.link_names_ = std::move(tree.link_names);

  robot.spheres_ = curobo ? parse_curobo_spheres(doc, robot, urdf_where, yaml_where)
                          : parse_spheres(doc, robot, urdf_where, yaml_where);
  if (robot.workspace_dim_ == 2) check_planar_spheres(robot, yaml_where);
  return robot;
}

int UrdfRobot::link_index(const std::string& name) const {
  const auto it = std::find(link_names_.begin(), link_names_.end(), name);
  return it == link_names_.end() ? -1 : static_cast<int>(it - link_names_.begin());
}

void UrdfRobot::frames(const VecX& q, std::vector<Pose3>* link_frames,
                       std::vector<Pose3>* joint_frames) const {
  link_frames->resize(links_.size());
  joint_frames->resize(links_.size());
  (*link_frames)[0] = base_dof_ == 3 ? planar_base_pose(q[0], q[1], q[2]) : Pose3::Identity();
  (*joint_frames)[0] = (*link_frames)[0];
  for (size_t i = 1; i < links_.size(); ++i) {
    const Link& L = links_[i];
    const Pose3 J = (*link_frames)[L.parent] * L.origin;
    (*joint_frames)[i] = J;
    const double v = (L.q_index >= 0 ? L.multiplier * q[L.q_index] : 0.0) + L.offset;
    switch (L.kind) {
      case JointKind::kRevolute: {
        Pose3 M = Pose3::Identity();
        M.linear() = Eigen::AngleAxisd(v, L.axis).toRotationMatrix();
        (*link_frames)[i] = J * M;
        break;
      }
      case JointKind::kPrismatic:
        (*link_frames)[i] = J * translation(v * L.axis);
        break;
      default:
        (*link_frames)[i] = J;
    }
  }
}

std::vector<Pose3> UrdfRobot::link_poses(const VecX& q) const {
  check_configuration(q, dof_, name_);
  std::vector<Pose3> link_frames, joint_frames;
  frames(q, &link_frames, &joint_frames);
  return link_frames;
}

void UrdfRobot::sphere_centres(const VecX& q, std::vector<Vec3>* centres,
                               std::vector<Mat3X>* J_p_q) const {
  check_configuration(q, dof_, name_);
  std::vector<Pose3> link_frames, joint_frames;
  frames(q, &link_frames, &joint_frames);
  centres->resize(spheres_.size());
  if (J_p_q) J_p_q->resize(spheres_.size());
  for (size_t s = 0; s < spheres_.size(); ++s) {
    const BodySphere& b = spheres_[s];
    const Vec3 p = link_frames[b.link] * b.centre_m;
    (*centres)[s] = p;
    if (!J_p_q) continue;
    Mat3X& J = (*J_p_q)[s];
    J = Mat3X::Zero(3, dof_);
    if (base_dof_ == 3) {
      J(0, 0) = 1.0;
      J(1, 1) = 1.0;
      J.col(2) = Vec3(-(p.y() - q[1]), p.x() - q[0], 0.0);  // e_z × (p − (x, y, 0))
    }
    for (const int a : links_[b.link].chain) {
      const Link& L = links_[a];
      if (L.q_index < 0 || L.kind == JointKind::kRoot || L.kind == JointKind::kFixed) continue;
      const Vec3 axis = joint_frames[a].linear() * L.axis;
      if (L.kind == JointKind::kRevolute) {
        J.col(L.q_index) += L.multiplier * axis.cross(p - joint_frames[a].translation());
      } else {
        J.col(L.q_index) += L.multiplier * axis;
      }
    }
  }
}

}  // namespace rhap::robot
