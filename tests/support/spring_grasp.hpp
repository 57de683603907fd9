// A quasi-static grasp without a physics engine, for closed-loop tests of the
// controller: ideal joint servos (the hand is where it was commanded), and each
// fingertip contact a 3-D linear spring between a point fixed on the distal link
// and a point fixed on a free rigid object (its stiffness across the normal
// may be lower than along it). Every cycle the object pose is
// solved for static equilibrium (springs + gravity) by Newton's method.
#pragma once

#include <vector>

#include <Eigen/LU>

#include <inhand/inhand.hpp>

namespace inhand_test {

struct SpringGrasp {
  using Model = inhand::ShadowHandModel<double>;
  const Model& model;
  inhand::HandData<double, 5, 5> data;
  Eigen::VectorXd q;                       // joint angles (= last command)
  std::vector<int> fingers;                // fingers in contact
  std::vector<Eigen::Vector3d> tip_local;  // contact point in the distal frame
  std::vector<Eigen::Vector3d> obj_local;  // attachment point in the object frame
  std::vector<Eigen::Vector3d> n_local;    // contact normal (finger into object), object frame
  inhand::Pose<double> object;
  double stiffness = 500.0;  // N/m per contact, along the normal
  /// Tangential stiffness as a fraction of `stiffness` (1: an isotropic
  /// spring; small: the contact carries little across its normal, like
  /// friction about to slide).
  double tangential_ratio = 1.0;
  double mass = 0.05;  // kg
  Eigen::Vector3d gravity{0, 0, -9.81};

  /// Grasps with contacts at the pads of @p contact_fingers at pose q0, each
  /// preloaded with @p preload newtons; normals point at the object centre
  /// (the contacts' centroid).
  SpringGrasp(const Model& m, const Eigen::VectorXd& q0, std::vector<int> contact_fingers, double preload)
      : model(m), data(m), q(q0), fingers(std::move(contact_fingers)) {
    EXPECT_EQ(inhand::forwardKinematics(model, data, q), inhand::Status::kOk);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> pts;
    for (int f : fingers) {
      const auto& c = model.fingers[std::size_t(f)];
      const Eigen::Vector3d local = c.fingertip.center - c.fingertip.radius * Eigen::Vector3d::UnitY();
      tip_local.push_back(local);
      pts.push_back(data.finger[std::size_t(f)].link.back().act(local));
      centroid += pts.back();
    }
    centroid /= double(fingers.size());
    object.translation = centroid;
    for (std::size_t k = 0; k < fingers.size(); ++k) {
      const Eigen::Vector3d n = (centroid - pts[k]).normalized();
      n_local.push_back(n);
      obj_local.push_back(pts[k] + n * (preload / stiffness) - centroid);  // the tip sits preload/K inside
    }
    settle();
  }

  Eigen::Vector3d tipPoint(std::size_t k) const {
    return data.finger[std::size_t(fingers[k])].link.back().act(tip_local[k]);
  }
  Eigen::Vector3d springForce(std::size_t k, const inhand::Pose<double>& x) const {  // on the object
    const Eigen::Vector3d d = tipPoint(k) - x.act(obj_local[k]);
    const Eigen::Vector3d n = x.rotation * n_local[k];
    return stiffness * (tangential_ratio * d + (1 - tangential_ratio) * n * n.dot(d));
  }
  Eigen::Matrix<double, 6, 1> residual(const inhand::Pose<double>& x) const {
    Eigen::Matrix<double, 6, 1> r;
    r.head<3>() = mass * gravity;
    r.tail<3>().setZero();
    for (std::size_t k = 0; k < fingers.size(); ++k) {
      const Eigen::Vector3d f = springForce(k, x);
      r.head<3>() += f;
      r.tail<3>() += (x.act(obj_local[k]) - x.translation).cross(f);
    }
    return r;
  }
  static inhand::Pose<double> perturb(const inhand::Pose<double>& x, const Eigen::Matrix<double, 6, 1>& d) {
    inhand::Pose<double> y = x;
    y.translation += d.head<3>();
    y.rotation = inhand::expSO3<double>(Eigen::Vector3d(d.tail<3>())) * x.rotation;
    return y;
  }
  /// Static equilibrium of the object for the current finger positions.
  void settle() {
    for (int it = 0; it < 20; ++it) {
      const Eigen::Matrix<double, 6, 1> r0 = residual(object);
      if (r0.norm() < 1e-12) break;
      Eigen::Matrix<double, 6, 6> jac;
      for (int i = 0; i < 6; ++i) {
        Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
        d[i] = 1e-7;
        jac.col(i) = (residual(perturb(object, d)) - r0) / 1e-7;
      }
      object = perturb(object, jac.fullPivLu().solve(-r0));
    }
  }
  /// Moves the hand to @p q_new (ideal servos) and lets the object settle.
  void apply(const Eigen::VectorXd& q_new) {
    q = q_new;
    EXPECT_EQ(inhand::forwardKinematics(model, data, q), inhand::Status::kOk);
    settle();
  }
  /// Fills the controller input: q, contacts (tip points, object normals, normal force), object pose.
  template <typename Input>
  void measure(Input& in, double time) const {
    in.q = q;
    in.time = time;
    in.object_pose = object;
    for (auto& c : in.contact) c.valid = false;
    for (std::size_t k = 0; k < fingers.size(); ++k) {
      auto& c = in.contact[std::size_t(fingers[k])];
      c.valid = true;
      c.point = tipPoint(k);
      c.normal = object.rotation * n_local[k];
      c.force = c.normal.dot(springForce(k, object));
    }
  }
};

/// The grasp-like Shadow pose used by the closed-loop tests: fingers flexed,
/// thumb rotated toward them. The thumb joints were chosen (grid search) for a
/// well-conditioned pad Jacobian (sigma_min 0.033 m; fingers 0.022 m).
inline Eigen::VectorXd shadowGraspPose(const inhand::ShadowHandModel<double>& model) {
  Eigen::VectorXd q = model.neutralConfiguration();
  for (const char* f : {"FF", "MF", "RF", "LF"}) {
    const std::string p = f;
    q[model.jointIndex(p + "J3")] = 0.8;
    q[model.jointIndex(p + "J2")] = 0.6;
    q[model.jointIndex(p + "J1")] = 0.4;
  }
  q[model.jointIndex("THJ5")] = 0.30;
  q[model.jointIndex("THJ4")] = 1.15;
  q[model.jointIndex("THJ3")] = 0.10;
  q[model.jointIndex("THJ2")] = 0.45;
  q[model.jointIndex("THJ1")] = 1.40;
  return q;
}

}  // namespace inhand_test
