// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// Hand description files (docs/simulation.md, "Hand description files"): a
// JSON file that names a URDF, how to read it (fingertips, finger names,
// root and palm links, couplings, contact spheres) and what the grasp routine
// needs that the URDF does not say (GraspHand), turned into a SimHand.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "inhand_sim/hands.hpp"

#if INHAND_SIM_WITH_URDF
#include <inhand/io/urdf.hpp>
#endif

namespace inhand_sim {
namespace {

using Json = nlohmann::json;

/// Thrown inside the reader; loadSimHand() turns it into its error text.
struct DescriptionError {
  std::string what;
};

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw DescriptionError{where.empty() ? what : where + ": " + what};
}

/// @p object's keys must be among @p known (catches misspelt keys).
void onlyKeys(const Json& object, const std::string& where, const std::set<std::string>& known) {
  if (!object.is_object()) bad(where, "needs to be a JSON object");
  for (const auto& item : object.items())
    if (!known.count(item.key())) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      bad(where, "unknown key '" + item.key() + "' (known: " + list + ")");
    }
}

double number(const Json& j, const std::string& where) {
  if (!j.is_number()) bad(where, "needs a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) bad(where, "needs a finite number");
  return x;
}

std::string text(const Json& j, const std::string& where) {
  if (!j.is_string() || j.get<std::string>().empty()) bad(where, "needs a non-empty string");
  return j.get<std::string>();
}

std::vector<double> numbers(const Json& j, const std::string& where, std::size_t count) {
  if (!j.is_array() || (count > 0 && j.size() != count))
    bad(where, count > 0 ? "needs an array of " + std::to_string(count) + " numbers" : "needs an array of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(number(j[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

Eigen::Vector3d vector3(const Json& j, const std::string& where) {
  const std::vector<double> v = numbers(j, where, 3);
  return {v[0], v[1], v[2]};
}

std::vector<std::string> texts(const Json& j, const std::string& where) {
  if (!j.is_array() || j.empty()) bad(where, "needs a non-empty array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(text(j[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

/// The pose {"xyz": [x, y, z], "rpy": [roll, pitch, yaw]} (URDF's convention:
/// R = Rz(yaw) Ry(pitch) Rx(roll)); either key may be left out (zero).
inhand::Pose<double> pose(const Json& j, const std::string& where) {
  onlyKeys(j, where, {"xyz", "rpy"});
  inhand::Pose<double> p;
  if (j.contains("xyz")) p.translation = vector3(j["xyz"], where + ".xyz");
  if (j.contains("rpy")) {
    const Eigen::Vector3d rpy = vector3(j["rpy"], where + ".rpy");
    p.rotation =
        (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
  }
  return p;
}

/// The finger of @p model called @p name.
int finger(const SimModel& model, const Json& j, const std::string& where) {
  const std::string name = text(j, where);
  const int f = model.fingerIndex(name);
  if (f < 0) {
    std::string list;
    for (const auto& chain : model.fingers) list += (list.empty() ? "" : ", ") + chain.name;
    bad(where, "no finger '" + name + "' in the model (its fingers: " + list + ")");
  }
  return f;
}

Json readJson(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) bad("", "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) bad("", "cannot be opened");
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) bad("", "cannot be read");
  try {
    return Json::parse(contents.str());
  } catch (const Json::parse_error& e) {
    bad("", std::string("is not valid JSON: ") + e.what());
  }
}

#if INHAND_SIM_WITH_URDF
inhand::UrdfHandSpec urdfSpec(const Json& d) {
  inhand::UrdfHandSpec spec;
  spec.fingertips = texts(d.at("fingertips"), "fingertips");
  if (d.contains("finger_names")) {
    spec.options.finger_names = texts(d["finger_names"], "finger_names");
    if (spec.options.finger_names.size() != spec.fingertips.size())
      bad("finger_names", "needs one name per fingertip (" + std::to_string(spec.fingertips.size()) + ")");
  }
  if (d.contains("root_link")) spec.options.root_link = text(d["root_link"], "root_link");
  if (d.contains("palm_link")) spec.options.palm_link = text(d["palm_link"], "palm_link");
  if (d.contains("couplings")) {
    const Json& c = d["couplings"];
    if (!c.is_object()) bad("couplings", "needs a JSON object (leader joint: coupling)");
    for (const auto& item : c.items()) {
      const std::string where = "couplings." + item.key();
      onlyKeys(item.value(), where, {"name", "lower", "upper"});
      if (!item.value().contains("name") || !item.value().contains("lower") || !item.value().contains("upper"))
        bad(where, "needs name, lower and upper");
      spec.options.couplings[item.key()] = inhand::UrdfCoupling{text(item.value()["name"], where + ".name"),
                                                                number(item.value()["lower"], where + ".lower"),
                                                                number(item.value()["upper"], where + ".upper")};
    }
  }
  if (d.contains("fingertip_spheres")) {
    const Json& s = d["fingertip_spheres"];
    if (!s.is_object()) bad("fingertip_spheres", "needs a JSON object (fingertip link: sphere)");
    for (const auto& item : s.items()) {
      const std::string where = "fingertip_spheres." + item.key();
      onlyKeys(item.value(), where, {"center", "radius"});
      if (!item.value().contains("center") || !item.value().contains("radius")) bad(where, "needs center and radius");
      inhand::ContactSphere<double> sphere;
      sphere.center = vector3(item.value()["center"], where + ".center");
      sphere.radius = number(item.value()["radius"], where + ".radius");
      if (!(sphere.radius > 0)) bad(where + ".radius", "needs to be > 0");
      spec.options.fingertip_spheres[item.key()] = sphere;
    }
  }
  return spec;
}
#endif

/// GraspHand from the description's "grasp" object.
GraspHand graspHand(const Json& g, const SimModel& model) {
  onlyKeys(g, "grasp",
           {"fingers", "thumb", "start_posture", "pad_normal", "palm_face_y", "object_z", "object_gap",
            "object_x_shifts", "thumb_x_shifts"});
  if (!g.contains("fingers") || !g.contains("thumb")) bad("grasp", "needs fingers and thumb");
  GraspHand out;
  const Json& fingers = g["fingers"];
  if (!fingers.is_array() || fingers.empty()) bad("grasp.fingers", "needs a non-empty array of finger names");
  for (std::size_t i = 0; i < fingers.size(); ++i)
    out.fingers.push_back(finger(model, fingers[i], "grasp.fingers[" + std::to_string(i) + "]"));
  out.thumb = finger(model, g["thumb"], "grasp.thumb");

  // Fingers not listed keep q = 0 clamped into their limits.
  out.start_posture = model.neutralConfiguration();
  if (g.contains("start_posture")) {
    const Json& s = g["start_posture"];
    if (!s.is_object()) bad("grasp.start_posture", "needs a JSON object (finger name: joint angles)");
    for (const auto& item : s.items()) {
      const std::string where = "grasp.start_posture." + item.key();
      const int f = finger(model, Json(item.key()), where);
      const int n = model.fingers[std::size_t(f)].numJoints();
      const std::vector<double> q = numbers(item.value(), where, std::size_t(n));
      for (int k = 0; k < n; ++k) out.start_posture[model.fingerOffset(f) + k] = q[std::size_t(k)];
    }
  }

  // One direction for every pad, or one per finger (the rest: -y).
  out.pad_normal.assign(std::size_t(model.numFingers()), Eigen::Vector3d(0, -1, 0));
  if (g.contains("pad_normal")) {
    const Json& p = g["pad_normal"];
    const auto unit = [](const Eigen::Vector3d& n, const std::string& where) {
      if (!(n.norm() > 1e-9)) bad(where, "needs a non-zero direction");
      return Eigen::Vector3d(n.normalized());
    };
    if (p.is_array()) {
      out.pad_normal.assign(std::size_t(model.numFingers()), unit(vector3(p, "grasp.pad_normal"), "grasp.pad_normal"));
    } else if (p.is_object()) {
      for (const auto& item : p.items()) {
        const std::string where = "grasp.pad_normal." + item.key();
        out.pad_normal[std::size_t(finger(model, Json(item.key()), where))] = unit(vector3(item.value(), where), where);
      }
    } else {
      bad("grasp.pad_normal", "needs [x, y, z] or a JSON object (finger name: [x, y, z])");
    }
  }
  if (g.contains("palm_face_y")) out.palm_face_y = number(g["palm_face_y"], "grasp.palm_face_y");
  if (g.contains("object_z")) {
    const std::vector<double> z = numbers(g["object_z"], "grasp.object_z", 2);
    out.object_z_min = z[0];
    out.object_z_max = z[1];
  }
  if (g.contains("object_gap")) {
    const std::vector<double> gap = numbers(g["object_gap"], "grasp.object_gap", 2);
    out.object_gap_min = gap[0];
    out.object_gap_max = gap[1];
  }
  if (g.contains("object_x_shifts")) out.object_x_shifts = numbers(g["object_x_shifts"], "grasp.object_x_shifts", 0);
  if (g.contains("thumb_x_shifts")) out.thumb_x_shifts = numbers(g["thumb_x_shifts"], "grasp.thumb_x_shifts", 0);
  return out;
}

}  // namespace

std::string handDescriptionPath(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.extension() == ".urdf") return std::filesystem::path(p).replace_extension(".hand.json").string();
  return path;
}

bool loadSimHand(const std::string& path, SimHand& hand, std::string& error) {
  const std::string description = handDescriptionPath(path);
  try {
    const Json d = readJson(description);
    onlyKeys(d, "",
             {"format", "urdf", "fingertips", "finger_names", "root_link", "palm_link", "couplings",
              "fingertip_spheres", "mount", "grasp"});
    if (!d.contains("format") || d["format"] != "inhand-hand 1") bad("format", "needs to be \"inhand-hand 1\"");
    if (!d.contains("urdf") || !d.contains("fingertips") || !d.contains("grasp"))
      bad("", "needs urdf, fingertips and grasp");
    std::filesystem::path urdf(text(d["urdf"], "urdf"));
    if (urdf.is_relative()) urdf = std::filesystem::path(description).parent_path() / urdf;
#if INHAND_SIM_WITH_URDF
    const inhand::UrdfHandSpec spec = urdfSpec(d);
    SimModel model;
    try {
      model = inhand::handModelFromUrdfFile(urdf.string(), spec);
    } catch (const inhand::UrdfError& e) {
      bad("urdf", e.what());
    }
    SimHand out;
    out.name = path;
    if (d.contains("mount")) out.mount = pose(d["mount"], "mount");
    out.model = mountedModel(model, out.mount);
    out.grasp = graspHand(d["grasp"], out.model);
    const std::string problem = out.validate();
    if (!problem.empty()) bad("", problem);
    hand = std::move(out);
    return true;
#else
    bad("urdf", "this build of inhand_sim has no URDF loader (configure with liburdfdom-dev installed)");
#endif
  } catch (const DescriptionError& e) {
    error = "hand description '" + description + "'" + (e.what.empty() ? "" : ": ") + e.what;
  } catch (const Json::exception& e) {
    error = "hand description '" + description + "': " + e.what();
  }
  return false;
}

}  // namespace inhand_sim
