// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inhand_sim {

SensorModel::SensorModel(const SimModel& model, const NoiseOptions& params)
    : model_(model), params_(params), rng_(params.seed), dropout_left_(std::size_t(model.numFingers()), 0) {
  // Taxels: a Fibonacci (golden-angle) pattern on a spherical cap of the
  // fingertip sphere, centred on the pad direction (-y of the distal link,
  // tilted 20 deg toward the tip), so that they are evenly spread.
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  const Eigen::Vector3d centre_dir = Eigen::Vector3d(0, -std::cos(0.35), std::sin(0.35));
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d ey = centre_dir.cross(ex);
  for (const auto& chain : model.fingers) {
    std::vector<Eigen::Vector3d> t;
    const int n = std::max(1, params.taxels);
    const double cmin = std::cos(params.pad_angle);
    for (int i = 0; i < n; ++i) {
      const double c = 1.0 - (1.0 - cmin) * (i + 0.5) / n;  // uniform in area on the cap
      const double s = std::sqrt(std::max(0.0, 1 - c * c));
      const double phi = golden * i;
      const Eigen::Vector3d d = c * centre_dir + s * (std::cos(phi) * ex + std::sin(phi) * ey);
      t.push_back(chain.fingertip.center + chain.fingertip.radius * d);
    }
    taxels_.push_back(t);
  }
}

double SensorModel::taxelPitch(int f) const {
  const auto& t = taxels_[std::size_t(f)];
  double sum = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < t.size(); ++j)
      if (i != j) best = std::min(best, (t[i] - t[j]).norm());
    sum += best;
  }
  return t.size() > 1 ? sum / double(t.size()) : 0.0;
}

std::vector<Measurement> SensorModel::measure(const std::vector<ContactReading>& truth,
                                              const std::vector<inhand::Pose<double>>& distal) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Measurement> out(truth.size());
  for (std::size_t f = 0; f < truth.size(); ++f) {
    const ContactReading& r = truth[f];
    Measurement& m = out[f];
    // Dropouts: a running one hides the contact; a new one may start.
    if (dropout_left_[f] > 0) {
      --dropout_left_[f];
      continue;
    }
    if (params_.dropout_probability > 0 && uniform(rng_) < params_.dropout_probability) {
      dropout_left_[f] = std::max(0, params_.dropout_cycles - 1);
      continue;
    }
    if (!r.in_contact) continue;
    m.valid = true;
    m.force = r.normal_force + params_.force_sigma * gauss(rng_);
    if (params_.tactile_array) {
      // Activated taxels: those within 1.5 pitches of the true point (on/off);
      // the reported point is their centroid, put back onto the pad surface, and
      // the normal the pad's known shape there. Few activation sets exist, so the
      // reported locations are quantised like a real array's.
      const auto& taxels = taxels_[f];
      const double pitch = taxelPitch(int(f));
      const double reach = 1.5 * pitch;
      const Eigen::Vector3d p_local = r.point_local;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double weight = 0;
      std::size_t nearest = 0;
      double nearest_d = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < taxels.size(); ++i) {
        const double d = (taxels[i] - p_local).norm();
        if (d < nearest_d) {
          nearest_d = d;
          nearest = i;
        }
        if (d < reach) {
          sum += taxels[i];
          weight += 1.0;
        }
      }
      const auto& tip = model_.fingers[f].fingertip;
      Eigen::Vector3d local = weight > 0 ? Eigen::Vector3d(sum / weight) : taxels[nearest];
      local = tip.center + tip.radius * (local - tip.center).normalized();  // back onto the pad surface
      m.point = distal[f].act(local);
      m.normal = distal[f].rotation * (local - tip.center).normalized();
    } else {
      m.point = r.point + params_.position_sigma * Eigen::Vector3d(gauss(rng_), gauss(rng_), gauss(rng_));
      m.normal = r.normal;  // the paper perturbs positions and force magnitudes only
    }
  }
  return out;
}

}  // namespace inhand_sim
