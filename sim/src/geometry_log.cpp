// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/geometry_log.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "inhand/core/so3.hpp"
#include "inhand/kinematics/forward_kinematics.hpp"

namespace inhand_sim {

namespace {

void put(std::FILE* f, double x) { std::fprintf(f, ",%.7g", x); }

void putVector(std::FILE* f, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) put(f, v[k]);
}

/// Position and rotation vector of @p p, or 6 NaN.
void putPose(std::FILE* f, const std::optional<inhand::Pose<double>>& p) {
  if (!p) {
    for (int k = 0; k < 6; ++k) put(f, std::numeric_limits<double>::quiet_NaN());
    return;
  }
  putVector(f, p->translation);
  putVector(f, inhand::logSO3<double>(p->rotation));
}

}  // namespace

GeometryLog::GeometryLog(const std::string& dir, const Model& model, const SimOptions& sim, int every)
    : model_(model), data_(model), every_(every > 0 ? every : 1) {
  using Json = nlohmann::ordered_json;
  Json fingers = Json::array();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& chain : model.fingers) {
    fingers.push_back(
        {{"name", chain.name}, {"joints", chain.numJoints()}, {"fingertip_radius", chain.fingertip.radius}});
    const Eigen::Vector3d b = chain.joints[0].origin.translation;
    lo = lo.cwiseMin(b);
    hi = hi.cwiseMax(b);
  }
  const ObjectOptions& o = sim.object;
  Json object = {{"shape", toString(o.shape)}};
  switch (o.shape) {
    case ObjectShape::kSphere:
      object["radius"] = o.effectiveRadius();
      break;
    case ObjectShape::kCylinder:
      object["radius"] = o.effectiveRadius();
      object["height"] = o.height;
      break;
    case ObjectShape::kBox:
      object["size"] = {o.box_size.x(), o.box_size.y(), o.box_size.z()};
      break;
    case ObjectShape::kEllipsoid:
      object["semi_axes"] = {o.semi_axes.x(), o.semi_axes.y(), o.semi_axes.z()};
      break;
  }
  // The palm slab of the harness's visualizer: behind its front face, over the fingers' bases.
  const Json palm = {{"face_y", sim.palm_face_y},
                     {"x", {lo.x() - 0.012, hi.x() + 0.012}},
                     {"z", {lo.z() - 0.012, hi.z() + 0.012}},
                     {"thickness", 0.02}};
  const Json meta = {{"hand", model.name},
                     {"fingers", fingers},
                     {"palm", palm},
                     {"object", object},
                     {"gravity", {sim.gravity_vector.x(), sim.gravity_vector.y(), sim.gravity_vector.z()}},
                     {"every", every_},
                     {"frame", "palm"},
                     {"units", "m, rad, N"}};
  std::ofstream json(dir + "/geometry.json");
  json << meta.dump(2) << "\n";
  if (!json) {
    error_ = "cannot write " + dir + "/geometry.json";
    return;
  }
  file_ = std::fopen((dir + "/geometry.csv").c_str(), "w");
  if (!file_) {
    error_ = "cannot write " + dir + "/geometry.csv";
    return;
  }
  std::fprintf(file_, "time,phase");
  const auto xyz = [&](const std::string& prefix) {
    for (const char* a : {"x", "y", "z"}) std::fprintf(file_, ",%s%s", prefix.c_str(), a);
  };
  for (const char* pose : {"obj_", "est_", "des_"}) {
    xyz(pose);
    xyz(std::string(pose) + "r");
  }
  for (std::size_t f = 0; f < model.fingers.size(); ++f)
    for (int j = 0; j <= model.fingers[f].numJoints() + 1; ++j)
      xyz("f" + std::to_string(f) + "_p" + std::to_string(j) + "_");
  for (std::size_t f = 0; f < model.fingers.size(); ++f) {
    const std::string m = "f" + std::to_string(f) + "_m_", t = "f" + std::to_string(f) + "_t_";
    std::fprintf(file_, ",%svalid", m.c_str());
    xyz(m + "p");
    xyz(m + "n");
    std::fprintf(file_, ",%sforce,%scontact", m.c_str(), t.c_str());
    xyz(t + "p");
    xyz(t + "n");
    xyz(t + "f");
  }
  std::fprintf(file_, "\n");
}

GeometryLog::~GeometryLog() {
  if (file_) std::fclose(file_);
}

void GeometryLog::write(const Cycle& c) {
  if (!file_) return;
  const bool due = c.phase != last_phase_ || ++since_ >= every_;
  if (!due) return;
  since_ = 0;
  last_phase_ = c.phase;
  if (inhand::forwardKinematics(model_, data_, c.q) != inhand::Status::kOk) return;
  std::fprintf(file_, "%.6f,%d", c.time, c.phase);
  putPose(file_, c.object_pose);
  putPose(file_, c.estimated_pose);
  putPose(file_, c.desired_pose);
  for (std::size_t f = 0; f < model_.fingers.size(); ++f) {
    const auto& fd = data_.finger[f];
    for (const auto& link : fd.link) putVector(file_, link.translation);
    putVector(file_, fd.tip.translation);
    putVector(file_, fd.link.back().act(model_.fingers[f].fingertip.center));
  }
  for (std::size_t f = 0; f < model_.fingers.size(); ++f) {
    const Measurement m = f < c.measured.size() ? c.measured[f] : Measurement();
    const ContactReading t = f < c.truth.size() ? c.truth[f] : ContactReading();
    put(file_, m.valid ? 1 : 0);
    putVector(file_, m.point);
    putVector(file_, m.normal);
    put(file_, m.force);
    put(file_, t.in_contact ? 1 : 0);
    putVector(file_, t.point);
    putVector(file_, t.normal);
    putVector(file_, t.force);
  }
  std::fprintf(file_, "\n");
  ++rows_;
}

}  // namespace inhand_sim
