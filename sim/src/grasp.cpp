// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/grasp.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "hand_size.hpp"
#include "inhand/control/force_planner.hpp"

namespace inhand_sim {

namespace {

/// The kinematic data of a model type.
template <typename Model>
using DataOf = inhand::HandData<double, Model::kFingers, Model::kMaxJoints>;

constexpr double kReject = -1e9;  // score of an infeasible candidate

/// Signed distance in the object's own frame.
double localSignedDistance(const ObjectOptions& o, const Eigen::Vector3d& p, Eigen::Vector3d* n) {
  Eigen::Vector3d grad = Eigen::Vector3d::UnitZ();
  double d = 0;
  switch (o.shape) {
    case ObjectShape::kSphere: {
      const double r = o.effectiveRadius();
      const double len = p.norm();
      if (len > 0) grad = p / len;
      d = len - r;
      break;
    }
    case ObjectShape::kEllipsoid: {
      const Eigen::Vector3d a = o.semi_axes;
      const Eigen::Vector3d s = p.cwiseQuotient(a);
      const double k = s.norm();
      const Eigen::Vector3d g = p.cwiseQuotient(a.cwiseProduct(a));
      if (g.norm() > 0) grad = g.normalized();
      // First order: (k - 1) / |grad k|, with grad k = g / k.
      d = k > 0 ? (k - 1) * k / g.norm() : -a.minCoeff();
      break;
    }
    case ObjectShape::kCylinder: {
      const double r = o.effectiveRadius(), h = o.height / 2;
      const double rho = std::hypot(p.x(), p.y());
      const double dr = rho - r, dz = std::abs(p.z()) - h;
      const Eigen::Vector3d radial = rho > 0 ? Eigen::Vector3d(p.x() / rho, p.y() / rho, 0) : Eigen::Vector3d::UnitX();
      const Eigen::Vector3d axial(0, 0, p.z() >= 0 ? 1.0 : -1.0);
      if (dr > 0 && dz > 0) {
        d = std::hypot(dr, dz);
        grad = (dr * radial + dz * axial) / d;
      } else if (dr > dz) {
        d = dr;
        grad = radial;
      } else {
        d = dz;
        grad = axial;
      }
      break;
    }
    case ObjectShape::kBox: {
      const Eigen::Vector3d h = o.box_size / 2;
      const Eigen::Vector3d q = p.cwiseAbs() - h;
      const Eigen::Vector3d sign(p.x() >= 0 ? 1 : -1, p.y() >= 0 ? 1 : -1, p.z() >= 0 ? 1 : -1);
      const Eigen::Vector3d outside = q.cwiseMax(0.0);
      if (outside.norm() > 0) {
        d = outside.norm();
        grad = outside.cwiseProduct(sign) / d;
      } else {
        Eigen::Index i = 0;
        d = q.maxCoeff(&i);
        grad = Eigen::Vector3d::Zero();
        grad[i] = sign[i];
      }
      break;
    }
  }
  if (n) *n = grad;
  return d;
}

/// The object's half extent along palm y (for the palm clearance).
double extentAlongY(const ObjectOptions& o, const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d ey = rotation.transpose().col(1);  // palm y in object coordinates
  switch (o.shape) {
    case ObjectShape::kSphere:
      return o.effectiveRadius();
    case ObjectShape::kEllipsoid:
      return ey.cwiseProduct(o.semi_axes).norm();
    case ObjectShape::kCylinder: {
      const double c = std::abs(ey.z());
      return c * o.height / 2 + o.effectiveRadius() * std::sqrt(std::max(0.0, 1 - c * c));
    }
    case ObjectShape::kBox:
      return ey.cwiseAbs().dot(o.box_size / 2);
  }
  return 0;
}

/// Point where the ray start + t dir (start inside) leaves the surface.
bool surfacePoint(const ObjectOptions& o, const Eigen::Vector3d& start, const Eigen::Vector3d& dir,
                  Eigen::Vector3d* point, Eigen::Vector3d* normal) {
  if (objectSignedDistance(o, start) >= 0) return false;
  double lo = 0, hi = 0.2;
  if (objectSignedDistance(o, start + hi * dir) <= 0) return false;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (objectSignedDistance(o, start + mid * dir) < 0 ? lo : hi) = mid;
  }
  *point = start + hi * dir;
  objectSignedDistance(o, *point, normal);
  return true;
}

/// GraspPlan::imbalance: what unit forces along finger normals summing to
/// @p finger_sum and the best thumb force along @p n_th leave [per unit grip force].
double oppositionImbalance(const Eigen::Vector3d& finger_sum, const Eigen::Vector3d& n_th) {
  return (finger_sum - finger_sum.dot(n_th) * n_th).norm();
}

/// Smallest distance of @p fingers' joints in @p q to a limit [rad] (at most 1).
template <typename Model>
double jointMargin(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& lower,
                   const Eigen::VectorXd& upper, const std::vector<int>& fingers) {
  double margin = 1;
  for (int f : fingers) {
    const int o = model.fingerOffset(f), n = model.fingers[std::size_t(f)].numJoints();
    margin = std::min(margin, std::min((q - lower).segment(o, n).minCoeff(), (upper - q).segment(o, n).minCoeff()));
  }
  return margin;
}

/// Newton-like iterations of inhand's hand IK driving the fingertip sphere
/// centres to @p centre. Returns the largest remaining error [m].
template <typename Model>
double solveTips(const Model& model, DataOf<Model>& data, const std::vector<Eigen::Vector3d>& centre,
                 Eigen::VectorXd& q, bool coupled, const std::vector<int>& fingers) {
  inhand::HandIkOptions<double, Model::kFingers, Model::kMaxJoints> params(model);
  params.options.velocity_limits = false;
  params.use_couplings = coupled;
  for (int f = 0; f < model.numFingers(); ++f) params.enabled[std::size_t(f)] = false;
  for (int f : fingers) params.enabled[std::size_t(f)] = true;
  inhand::HandIkResult<double, Model::kFingers, Model::kMaxJoints> result(model);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * model.numFingers());
  double worst = 1;
  for (int it = 0; it < 150; ++it) {
    if (inhand::forwardKinematics(model, data, q) != inhand::Status::kOk) return 1;
    worst = 0;
    for (int f : fingers) {
      const Eigen::Vector3d now =
          data.finger[std::size_t(f)].link.back().act(model.fingers[std::size_t(f)].fingertip.center);
      (void)inhand::setContact(model, data, f, now);
      Eigen::Vector3d e = centre[std::size_t(f)] - now;
      worst = std::max(worst, e.norm());
      if (e.norm() > 0.01) e *= 0.01 / e.norm();
      u.segment<3>(3 * f) = e;
    }
    if (worst < 1e-5) break;
    if (inhand::computeContactJacobians(model, data) != inhand::Status::kOk) return 1;
    (void)inhand::solveHandIk(model, data, u, q, 1.0, params, result);
    q = result.q_target;
  }
  return worst;
}

/// GraspPlan::q_through of @p plan: the joint-space line pre-grasp -> contact
/// continued as far again for each finger that stays inside its limits there;
/// a finger whose line leaves them instead gets the posture, by the IK from
/// q_contact, with its fingertip `approach` past the contact along the normal
/// (as near as the limits allow: solveHandIk clamps). The other fingers keep
/// the line, and with it the closing synergy that an IK posture's redundancy
/// would drift from.
template <typename Model>
Eigen::VectorXd throughPosture(const Model& model, const GraspPlan& plan) {
  const Eigen::VectorXd lower = model.lowerLimits(), upper = model.upperLimits();
  Eigen::VectorXd q = plan.q_contact + (plan.q_contact - plan.q_pregrasp);
  std::vector<int> outside;
  std::vector<Eigen::Vector3d> tip(std::size_t(model.numFingers()), Eigen::Vector3d::Zero());
  for (int f : plan.fingers) {
    const std::size_t i = std::size_t(f);
    const int o = model.fingerOffset(f), n = model.fingers[i].numJoints();
    const auto seg = q.segment(o, n);
    if (((seg - lower.segment(o, n)).array() >= 0).all() && ((upper.segment(o, n) - seg).array() >= 0).all()) continue;
    q.segment(o, n) = plan.q_contact.segment(o, n);  // (from the line's clamped end, the IK barely moved off the stops)
    tip[i] = plan.contact_point[i] + (model.fingers[i].fingertip.radius - plan.approach) * plan.contact_normal[i];
    outside.push_back(f);
  }
  if (!outside.empty()) {
    DataOf<Model> data(model);
    (void)solveTips(model, data, tip, q, plan.coupled, outside);
  }
  return q;
}

/// taskReach() with the caller's Data (@p plan's q_contact, contacts and
/// joint_margin set).
template <typename Model>
GraspTaskReach taskReachImpl(const Model& model, DataOf<Model>& data, const GraspPlan& plan,
                             const std::vector<inhand::Pose<double>>& task) {
  const Eigen::VectorXd lower = model.lowerLimits(), upper = model.upperLimits();
  GraspTaskReach reach;
  reach.margin = plan.joint_margin;
  if (task.empty()) return reach;
  // The fingertips carried rigidly with the object to each displacement, and
  // the IK's posture there: rolling is not modelled.
  const Eigen::Vector3d c = plan.object_pose.translation;
  std::vector<Eigen::Vector3d> tip(std::size_t(model.numFingers()), Eigen::Vector3d::Zero());
  for (int f : plan.fingers) {
    const std::size_t i = std::size_t(f);
    tip[i] = plan.contact_point[i] + model.fingers[i].fingertip.radius * plan.contact_normal[i];
  }
  for (const inhand::Pose<double>& move : task) {
    const Eigen::Matrix3d r = plan.reference * move.rotation * plan.reference.transpose();
    const Eigen::Vector3d t = plan.reference * move.translation;
    std::vector<Eigen::Vector3d> carried = tip;
    for (int f : plan.fingers) carried[std::size_t(f)] = c + t + r * (tip[std::size_t(f)] - c);
    Eigen::VectorXd q = plan.q_contact;
    reach.shortfall = std::max(reach.shortfall, solveTips(model, data, carried, q, plan.coupled, plan.fingers));
    reach.margin = std::min(reach.margin, jointMargin(model, q, lower, upper, plan.fingers));
  }
  return reach;
}

/// Smallest clearance of the hand's links (fingertip pads excepted) from the object.
template <typename Model>
double linkClearance(const Model& model, const DataOf<Model>& data, const ObjectOptions& o, double link_radius) {
  double worst = 1;
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto& fd = data.finger[std::size_t(f)];
    const auto& chain = model.fingers[std::size_t(f)];
    const int nj = chain.numJoints();
    for (int j = 0; j < nj; ++j) {
      const Eigen::Vector3d a = fd.link[std::size_t(j)].translation;
      const bool distal = j + 1 == nj;
      const Eigen::Vector3d b =
          distal ? fd.link[std::size_t(j)].act(chain.fingertip.center) : fd.link[std::size_t(j + 1)].translation;
      for (int k = 0; k <= 8; ++k) {
        const Eigen::Vector3d p = a + (b - a) * (k / 8.0);
        // The distal link's pad is the contact sphere: skip its neighbourhood.
        if (distal && (p - b).norm() < chain.fingertip.radius + link_radius) continue;
        worst = std::min(worst, objectSignedDistance(o, p) - link_radius);
      }
    }
  }
  return worst;
}

}  // namespace

double palmOverlap(const ObjectOptions& object, double palm_face_y) {
  return object.pose.translation.y() + extentAlongY(object, object.pose.rotation) - palm_face_y;
}

namespace {

/// @p pose displaced by @p move, given in the frame @p reference and turned
/// about the pose's own origin (an offset or a task displacement of the object).
inhand::Pose<double> displaced(const inhand::Pose<double>& pose, const Eigen::Matrix3d& reference,
                               const inhand::Pose<double>& move) {
  inhand::Pose<double> out = pose;
  out.translation += reference * move.translation;
  out.rotation = reference * move.rotation * reference.transpose() * pose.rotation;
  return out;
}

}  // namespace

double taskPalmOverlap(const ObjectOptions& object, double palm_face_y, const Eigen::Matrix3d& reference,
                       const std::vector<inhand::Pose<double>>& task) {
  double overlap = palmOverlap(object, palm_face_y);
  for (const inhand::Pose<double>& move : task) {
    ObjectOptions moved = object;
    moved.pose = displaced(object.pose, reference, move);
    overlap = std::max(overlap, palmOverlap(moved, palm_face_y));
  }
  return overlap;
}

double placeForGrasp(SimOptions& config, const GraspPlan& plan, const inhand::Pose<double>& offset,
                     const std::vector<inhand::Pose<double>>& task) {
  config.object.pose = displaced(plan.object_pose, plan.reference, offset);
  config.gravity_vector = plan.reference * Eigen::Vector3d(0, 0, -config.gravity_vector.norm());
  // Not inside the palm: frozen there, its face would kick the object away at
  // the release (a box 7 mm in left at 0.9 m/s, before any finger could act);
  // nor, with the task, pressed against it where the task turns or moves it.
  const double overlap = taskPalmOverlap(config.object, config.palm_face_y, plan.reference, task);
  const double shift = std::max(0.0, overlap + kPalmGap);
  config.object.pose.translation.y() -= shift;
  return shift;
}

namespace {

template <typename Model>
GraspPlan moveGraspPlanImpl(const Model& model, const GraspPlan& plan, const ObjectOptions& object,
                            const GraspPlanOptions& options) {
  GraspPlan moved = plan;
  moved.ok = false;
  if (!plan.ok) {
    moved.message = "no plan to move";
    return moved;
  }
  // The rigid motion from the planned object pose to the actual one, as a
  // rotation vector and the motion of the planned object centre.
  const Eigen::Vector3d w = inhand::logSO3<double>(object.pose.rotation * plan.object_pose.rotation.transpose());
  const Eigen::Vector3d shift = object.pose.translation - plan.object_pose.translation;
  const int nf = model.numFingers();
  const Eigen::VectorXd lower = model.lowerLimits(), upper = model.upperLimits();
  DataOf<Model> data(model);
  for (double s : {1.0, 0.75, 0.5, 0.25}) {
    const Eigen::Matrix3d dr = inhand::expSO3<double>(Eigen::Vector3d(s * w));
    const Eigen::Vector3d centre = plan.object_pose.translation + s * shift;
    // The object where the grasp is carried to (for the clearance check).
    ObjectOptions there = object;
    there.pose.rotation = dr * plan.object_pose.rotation;
    there.pose.translation = centre;
    std::vector<Eigen::Vector3d> tip(std::size_t(nf), Eigen::Vector3d::Zero()), pre = tip;
    for (int f : plan.fingers) {
      const std::size_t i = std::size_t(f);
      moved.contact_point[i] = centre + dr * (plan.contact_point[i] - plan.object_pose.translation);
      moved.contact_normal[i] = dr * plan.contact_normal[i];
      const double rt = model.fingers[i].fingertip.radius;
      tip[i] = moved.contact_point[i] + rt * moved.contact_normal[i];
      pre[i] = moved.contact_point[i] + (rt + plan.approach) * moved.contact_normal[i];
    }
    Eigen::VectorXd q = plan.q_contact, qp = plan.q_pregrasp;
    if (solveTips(model, data, tip, q, plan.coupled, plan.fingers) > 3e-4 ||
        solveTips(model, data, pre, qp, plan.coupled, plan.fingers) > 3e-4) {
      moved.message = "a fingertip cannot reach its contact on the moved object";
      continue;
    }
    (void)inhand::forwardKinematics(model, data, q);
    double clearance = linkClearance(model, data, there, options.link_radius);
    (void)inhand::forwardKinematics(model, data, qp);
    clearance = std::min(clearance, linkClearance(model, data, there, options.link_radius));
    if (clearance < options.min_clearance) {
      moved.message = "a link would touch the moved object";
      continue;
    }
    moved.object_pose = there.pose;
    moved.clearance = clearance;
    moved.joint_margin = jointMargin(model, q, lower, upper, plan.fingers);
    moved.q_contact = q;
    moved.q_pregrasp = qp;
    moved.carried = s;
    moved.message.clear();
    moved.ok = true;
    moved.q_through = throughPosture(model, moved);
    return moved;
  }
  moved.contact_point = plan.contact_point;
  moved.contact_normal = plan.contact_normal;
  return moved;
}

}  // namespace

GraspPlan moveGraspPlan(const SimHand& hand, const GraspPlan& plan, const ObjectOptions& object,
                        const GraspPlanOptions& options) {
  return detail::withHandSize(hand.model,
                              [&](const auto& model) { return moveGraspPlanImpl(model, plan, object, options); });
}

Eigen::Matrix3d referenceRotation(double theta) {
  return inhand::rotationAboutAxis<double>(Eigen::Vector3d::UnitX(), theta);
}

double objectSignedDistance(const ObjectOptions& object, const Eigen::Vector3d& point, Eigen::Vector3d* normal) {
  const Eigen::Vector3d local = object.pose.rotation.transpose() * (point - object.pose.translation);
  Eigen::Vector3d n;
  const double d = localSignedDistance(object, local, &n);
  if (normal) *normal = object.pose.rotation * n;
  return d;
}

namespace {

/// planGrasp() and replanGrasp(): with @p around the object stays where
/// object_in.pose puts it, in around's reference frame, and only the contacts
/// are searched (the IK starting from around's postures).
template <typename Model>
GraspPlan planGraspImpl(const Model& model, const GraspHand& hand, const ObjectOptions& object_in,
                        const GraspPlanOptions& options, const GraspPlan* around) {
  ObjectOptions object = object_in;
  // The object's own axes in the reference frame: its z (the cylinder's axis,
  // the box's 21 cm edge) along x_r, its y across the grasp (y_r).
  const Eigen::Matrix3d r_object = object.shape == ObjectShape::kSphere
                                       ? Eigen::Matrix3d::Identity()
                                       : inhand::rotationAboutAxis<double>(Eigen::Vector3d::UnitY(), M_PI / 2);
  const int nf = model.numFingers();
  DataOf<Model> data(model);
  const Eigen::VectorXd lower = model.lowerLimits(), upper = model.upperLimits();
  const int thumb = hand.thumb;
  std::vector<int> fingers;  // the grasping fingers but the thumb
  for (int f : hand.fingers)
    if (f != thumb) fingers.push_back(f);

  // The hand's start posture (fingers half closed, thumb across the palm).
  Eigen::VectorXd q0 = hand.start_posture;
  if (around) q0 = around->q_contact;
  const inhand::Actuation<double, Model::kFingers, Model::kMaxJoints> actuation(model);
  if (options.coupled) {  // J1 = J2 from the start: the actuated IK keeps it
    typename inhand::Actuation<double, Model::kFingers, Model::kMaxJoints>::JointVector v = q0;
    (void)actuation.project(v);
    q0 = v;
  }
  std::vector<double> knuckle_x(std::size_t(nf), 0);
  (void)inhand::forwardKinematics(model, data, q0);
  for (int f = 0; f < nf; ++f) knuckle_x[std::size_t(f)] = data.finger[std::size_t(f)].link[0].translation.x();
  // The object's x: the knuckle of the middle finger (of the two middle ones' mean) in x.
  std::vector<double> finger_x;
  for (int f : fingers) finger_x.push_back(knuckle_x[std::size_t(f)]);
  std::sort(finger_x.begin(), finger_x.end());
  const std::size_t mid = finger_x.size() / 2;
  const double centre_x = finger_x.size() % 2 ? finger_x[mid] : 0.5 * (finger_x[mid - 1] + finger_x[mid]);

  // One candidate: object centre height cz, gap to the palm, grasp angle
  // theta of the normals in the y-z plane, finger spread, thumb shift along x,
  // shift of the object (and of the contacts with it) along x;
  // the rays to the fingers' contacts start ray_dz along z_r from the centre,
  // the thumb's thumb_dz (a fixed object: cz, gap and theta are those of
  // `around`, and these shifts find where its normals oppose).
  struct Params {
    double cz, gap, theta, spread, thumb_dx, ray_dz, thumb_dz, shift;
  };
  // Why candidates were rejected (for the message when none is left).
  enum Reason { kMissed, kUnreachable, kPadAway, kLinkTouches, kPregrasp, kReasons };
  int rejected[kReasons] = {};
  const auto reject = [&](Reason r) {
    ++rejected[r];
    return kReject;
  };
  const auto why = [&] {
    return " (rejected: " + std::to_string(rejected[kMissed]) + " rays off the object, " +
           std::to_string(rejected[kUnreachable]) + " contacts out of reach, " + std::to_string(rejected[kPadAway]) +
           " pads facing away, " + std::to_string(rejected[kLinkTouches]) + " links touching, " +
           std::to_string(rejected[kPregrasp]) + " pre-grasps blocked)";
  };
  const auto evaluate = [&](const Params& k, GraspPlan& plan) -> double {
    plan = GraspPlan();
    if (around) {
      plan.reference = around->reference;
      plan.object_pose = object_in.pose;
    } else {
      plan.reference = referenceRotation(k.theta);
      plan.object_pose.rotation = plan.reference * r_object;
      const double ext_y = extentAlongY(object, plan.object_pose.rotation);
      plan.object_pose.translation =
          Eigen::Vector3d(centre_x + k.shift, hand.palm_face_y - options.min_clearance - k.gap - ext_y, k.cz);
    }
    ObjectOptions placed = object;
    placed.pose = plan.object_pose;
    const Eigen::Vector3d c = plan.object_pose.translation;
    // The rays to the contacts: along +-y_r of the reference from points on the
    // object's x_r line — or, for a fixed object, of the reference carried with
    // the object from around's pose to where it is (zero shifts and around's
    // spread then give around's contacts carried along: moveGraspPlan()).
    const Eigen::Matrix3d rays =
        around ? Eigen::Matrix3d(object_in.pose.rotation * around->object_pose.rotation.transpose() * around->reference)
               : plan.reference;
    const Eigen::Vector3d d = rays.col(1);  // from the object toward the fingers
    const double base_x = around ? around->object_pose.translation.x() : c.x();
    plan.fingers = hand.fingers;
    plan.thumb = thumb;
    plan.contact_point.assign(std::size_t(nf), Eigen::Vector3d::Zero());
    plan.contact_normal.assign(std::size_t(nf), Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> tip(std::size_t(nf), Eigen::Vector3d::Zero()), pre = tip;
    // The fingers' rays: their knuckles' x about centre_x, scaled by the
    // spread and carried along with the object's shift (base_x - centre_x).
    const auto finger_x = [&](int f) { return base_x + k.spread * (knuckle_x[std::size_t(f)] - centre_x); };
    double mean_x = 0;
    for (int f : fingers) mean_x += finger_x(f) / double(fingers.size());
    for (int f : hand.fingers) {
      const bool is_thumb = f == thumb;
      const double x = is_thumb ? mean_x + k.thumb_dx : finger_x(f);
      const Eigen::Vector3d start =
          around ? Eigen::Vector3d(c + (x - base_x) * rays.col(0) + (is_thumb ? k.thumb_dz : k.ray_dz) * rays.col(2))
                 : Eigen::Vector3d(x, c.y(), c.z());
      Eigen::Vector3d p, n;
      if (!surfacePoint(placed, start, is_thumb ? Eigen::Vector3d(-d) : d, &p, &n)) return reject(kMissed);
      const double rt = model.fingers[std::size_t(f)].fingertip.radius;
      plan.contact_point[std::size_t(f)] = p;
      plan.contact_normal[std::size_t(f)] = n;
      tip[std::size_t(f)] = p + rt * n;
      pre[std::size_t(f)] = p + (rt + options.approach) * n;
    }
    Eigen::VectorXd q = q0;
    if (solveTips(model, data, tip, q, options.coupled, hand.fingers) > 3e-4) return reject(kUnreachable);
    (void)inhand::forwardKinematics(model, data, q);
    for (int f : hand.fingers) {  // the pads face the object
      const Eigen::Vector3d toward =
          data.finger[std::size_t(f)].link.back().rotation.transpose() * (-plan.contact_normal[std::size_t(f)]);
      if (toward.dot(hand.pad_normal[std::size_t(f)]) < 0.5) return reject(kPadAway);
    }
    const double clearance = linkClearance(model, data, placed, options.link_radius);
    if (clearance < options.min_clearance) return reject(kLinkTouches);
    const double margin = jointMargin(model, q, lower, upper, plan.fingers);
    // Dexterity: the smallest singular value of each finger's contact Jacobian
    // (the direction it moves worst), joints near a limit counted out.
    double sigma = 1;  // (data holds the forward kinematics at q from above)
    for (int f : hand.fingers) {
      const std::size_t i = std::size_t(f);
      (void)inhand::setContact(model, data, f, plan.contact_point[i]);
    }
    (void)inhand::computeContactJacobians(model, data);
    for (int f : hand.fingers) {
      const std::size_t i = std::size_t(f);
      const int o = model.fingerOffset(f), n = model.fingers[i].numJoints();
      Eigen::MatrixXd j = data.finger[i].jacobian;
      for (int c = 0; c < n; ++c) {
        const double room = std::min(q[o + c] - lower[o + c], upper[o + c] - q[o + c]);
        j.col(c) *= std::min(1.0, room / options.dexterity_margin);
      }
      sigma = std::min(sigma, Eigen::JacobiSVD<Eigen::MatrixXd>(j).singularValues().minCoeff());
    }
    plan.dexterity = sigma;
    Eigen::VectorXd qp = q;
    if (solveTips(model, data, pre, qp, options.coupled, hand.fingers) > 3e-4) return reject(kPregrasp);
    (void)inhand::forwardKinematics(model, data, qp);
    if (linkClearance(model, data, placed, options.link_radius) < options.min_clearance) return reject(kPregrasp);
    plan.ok = true;
    plan.coupled = options.coupled;
    plan.q_contact = q;
    plan.q_pregrasp = qp;
    plan.joint_margin = margin;
    const GraspTaskReach reach = taskReachImpl(model, data, plan, options.task);
    plan.task_margin = reach.margin;
    plan.task_shortfall = reach.shortfall;
    plan.clearance = clearance;
    plan.approach = options.approach;
    plan.thumb_shift = k.thumb_dx;
    // Margin from the joint limits and clearance, normals near y.
    double misalignment = 0;  // normals away from the grasp axis (sphere, ellipsoid)
    for (int f : hand.fingers) misalignment += 1 - std::abs(plan.contact_normal[std::size_t(f)].dot(d));
    // Imbalance: unit forces on the fingers and the best thumb force along its
    // normal leave this net force [per unit grip force]; the planner would
    // have to make up for it with unequal forces.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int f : fingers) sum += plan.contact_normal[std::size_t(f)];
    const double imbalance = oppositionImbalance(sum, plan.contact_normal[std::size_t(thumb)]);
    plan.imbalance = imbalance;
    return std::min(reach.margin, 0.25) - options.task_shortfall_penalty * reach.shortfall +
           0.5 * std::min(clearance, 0.01) + 10 * std::min(sigma, 0.02) - options.tilt_penalty * std::abs(k.theta) -
           0.1 * misalignment - 10 * std::abs(k.thumb_dx) -
           options.imbalance_penalty * std::max(0.0, imbalance - options.imbalance_tolerance);
  };

  GraspPlan best, plan;
  Params best_k{};
  double best_score = kReject;
  const auto consider = [&](const Params& k) {
    const double score = evaluate(k, plan);
    if (score > best_score) {
      best_score = score;
      best = plan;
      best_k = k;
    }
  };
  if (around) {  // the object is where it is: only the contacts move
    const double theta = std::atan2(around->reference(2, 1), around->reference(1, 1));
    const auto search = [&](const std::vector<double>& thumb_shifts) {
      for (double spread : {1.0, 0.8, 0.6})
        for (double thumb_dx : thumb_shifts)
          for (double ray_dz = -0.006; ray_dz <= 0.00601; ray_dz += 0.002)
            for (double thumb_dz = -0.006; thumb_dz <= 0.00601; thumb_dz += 0.002)
              consider({0, 0, theta, spread, thumb_dx, ray_dz, thumb_dz, 0});
    };
    if (options.thumb_midline) search({0.0});
    if (!best.ok)
      search(options.thumb_midline ? std::vector<double>{-0.005, 0.005, 0.01}
                                   : std::vector<double>{-0.005, 0.0, 0.005, 0.01});
    if (!best.ok) {
      best = GraspPlan();
      best.message =
          "no posture of the thumb and the fingers reaches the object where it is with its links clear" + why();
    } else {
      best.q_through = throughPosture(model, best);
    }
    return best;
  }
  // Coarse grid, then a finer one around the best. The feasible postures of a
  // thin object lie in a narrow band of the gap and the angle (cylinders of
  // radius 11-13 mm can fall between the coarse steps): if the coarse grid
  // finds none, the same box with half the steps.
  // The fingers' rays start at their knuckles' x, or 0.6 of the way in
  // toward the centre; and where the object is too narrow for the 0.6 rays
  // (a small sphere in a wide hand), also at 0.8 of its half width.
  std::vector<double> spreads{1.0, 0.6};
  {
    double reach = 0;  // farthest knuckle from the object's centre along x
    for (int f : fingers) reach = std::max(reach, std::abs(knuckle_x[std::size_t(f)] - centre_x));
    const double half_width = object.shape == ObjectShape::kSphere     ? object.effectiveRadius()
                              : object.shape == ObjectShape::kCylinder ? object.height / 2
                              : object.shape == ObjectShape::kBox      ? object.box_size.z() / 2
                                                                       : object.semi_axes.z();
    if (0.6 * reach > 0.8 * half_width) spreads.push_back(0.8 * half_width / reach);
  }
  const auto grid = [&](double h, const std::vector<double>& thumb_shifts) {
    for (double shift : hand.object_x_shifts)
      for (double spread : spreads)
        for (double thumb_dx : thumb_shifts)
          for (double cz = hand.object_z_min; cz <= hand.object_z_max + 1e-4; cz += 0.015 * h)
            for (double gap = hand.object_gap_min; gap <= hand.object_gap_max + 1e-4; gap += 0.007 * h)
              for (double theta = -0.8; theta <= 1.4001; theta += 0.2 * h)
                consider({cz, gap, theta, spread, thumb_dx, 0, 0, shift});
  };
  // The thumb on the fingers' midline first (GraspPlanOptions::thumb_midline),
  // then the hand's shifts.
  std::vector<std::vector<double>> thumb_searches{hand.thumb_x_shifts};
  if (options.thumb_midline) {
    std::vector<double>& others = thumb_searches.front();
    others.erase(std::remove(others.begin(), others.end(), 0.0), others.end());
    thumb_searches.insert(thumb_searches.begin(), std::vector<double>{0.0});
  }
  for (const auto& thumb_shifts : thumb_searches) {
    if (thumb_shifts.empty()) continue;
    grid(1.0, thumb_shifts);
    if (!best.ok) grid(0.5, thumb_shifts);
    if (best.ok) break;
  }
  if (!best.ok) {
    best = GraspPlan();
    best.message = "no posture of the thumb and the fingers reaches the object with its links clear" + why();
    return best;
  }
  const Params c = best_k;
  for (double dz = -0.0075; dz <= 0.00751; dz += 0.0025)
    for (double dg = -0.0035; dg <= 0.00351; dg += 0.00175)
      for (double dt = -0.1; dt <= 0.1001; dt += 0.05)
        if (c.gap + dg >= 0) consider({c.cz + dz, c.gap + dg, c.theta + dt, c.spread, c.thumb_dx, 0, 0, c.shift});
  best.q_through = throughPosture(model, best);
  return best;
}

}  // namespace

GraspTaskReach taskReach(const SimHand& hand, const GraspPlan& plan, const std::vector<inhand::Pose<double>>& task) {
  if (!plan.ok) return {};
  return detail::withHandSize(hand.model, [&](const auto& model) {
    DataOf<std::decay_t<decltype(model)>> data(model);
    return taskReachImpl(model, data, plan, task);
  });
}

GraspPlan planGrasp(const SimHand& hand, const ObjectOptions& object, const GraspPlanOptions& options) {
  return detail::withHandSize(
      hand.model, [&](const auto& model) { return planGraspImpl(model, hand.grasp, object, options, nullptr); });
}

GraspPlan replanGrasp(const SimHand& hand, const GraspPlan& plan, const ObjectOptions& object,
                      const GraspPlanOptions& options) {
  if (!plan.ok) {
    GraspPlan none;
    none.message = "no plan to start from";
    return none;
  }
  // The object's pose is given, so what the new plan can still improve is
  // the opposition: every bit of imbalance counts (planGrasp() lets 0.5 pass).
  GraspPlanOptions strict = options;
  strict.imbalance_tolerance = 0;
  return detail::withHandSize(
      hand.model, [&](const auto& model) { return planGraspImpl(model, hand.grasp, object, strict, &plan); });
}

namespace {

template <typename Model>
GraspResult runGraspImpl(Engine& sim, ControlLoop& loop, const Model& model, const GraspPlan& plan,
                         const GraspOptions& options, CsvLog* log) {
  GraspResult result;
  const int nf = model.numFingers();
  result.force.assign(std::size_t(nf), 0.0);
  result.force_target.assign(std::size_t(nf), 0.0);
  if (!plan.ok) {
    result.message = "no grasp plan: " + plan.message;
    return result;
  }
  sim.setJointAngles(plan.q_pregrasp);
  if (!sim.objectFrozen()) sim.freezeObject();

  // Closing: each finger's targets move from the pre-grasp posture to the
  // contact posture and on to the plan's q_through (the tip `approach` past
  // the contact) until that finger senses contact.
  std::vector<double> s(std::size_t(nf), 0.0);
  std::vector<bool> touching(std::size_t(nf), false);
  Eigen::VectorXd q_target = plan.q_pregrasp;
  const double rate = options.close_speed / std::max(1e-3, plan.approach);  // fraction of the approach per second
  const double t0 = sim.time();
  bool all = false;
  loop.runUntil(
      t0 + options.max_close_time,
      [&](Cycle& c) {
        all = true;
        for (int f : plan.fingers) {
          const std::size_t i = std::size_t(f);
          if (!touching[i] && c.truth[i].in_contact) touching[i] = true;
          if (!touching[i]) s[i] = std::min(2.0, s[i] + rate * loop.period());
          all = all && touching[i];
          const int o = model.fingerOffset(f), n = model.fingers[i].numJoints();
          if (s[i] <= 1 || plan.q_through.size() != plan.q_contact.size())
            q_target.segment(o, n) =
                plan.q_pregrasp.segment(o, n) + s[i] * (plan.q_contact - plan.q_pregrasp).segment(o, n);
          else  // past the planned contact: on toward q_through
            q_target.segment(o, n) =
                plan.q_contact.segment(o, n) + (s[i] - 1) * (plan.q_through - plan.q_contact).segment(o, n);
        }
        c.q_target = q_target;
        if (all && result.contact_time == 0) result.contact_time = c.time;
      },
      0, log, [&](const Cycle&) { return all; });
  if (!sim.error().empty()) {
    result.message = "simulation stopped while closing: " + sim.error();
    result.q_target = q_target;
    return result;
  }
  for (int f : plan.fingers) {
    if (!touching[std::size_t(f)]) {
      result.message = std::string("finger ") + model.fingers[std::size_t(f)].name + " did not reach the object";
      result.q_target = q_target;
      return result;
    }
  }

  // Squeezing: force shares from the planned normals. Force of finger f on
  // the object: -F_f n_f. Fingers F_f = grip force, the thumb balances their
  // sum along its normal. That leaves a moment where the thumb is not at the
  // fingers' mean x (the cylinder's plan: 1 cm off), hence balance_moment.
  const std::size_t th = std::size_t(plan.thumb);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int f : plan.fingers) {
    if (std::size_t(f) == th) continue;
    result.force_target[std::size_t(f)] = options.grip_force;
    sum += options.grip_force * plan.contact_normal[std::size_t(f)];
  }
  result.force_target[th] = std::max(options.grip_force, -sum.dot(plan.contact_normal[th]));
  if (options.balance_moment) {  // shares that balance the moment as well, close to those
    // On the contacts as the fingers touched them (the object may not be where it was planned).
    const auto touched = sim.contacts();
    inhand::ForcePlanInput<double, Model::kFingers> shares(nf);
    inhand::ForcePlanResult<double, Model::kFingers> planned(nf);
    bool all_touch = true;  // (a finger that bounced off: every finger keeps the uniform share)
    for (int f : plan.fingers) {
      const std::size_t i = std::size_t(f);
      all_touch = all_touch && touched[i].in_contact;
      shares.active[i] = true;
      shares.normal[i] = touched[i].normal;  // finger into object
      shares.point[i] = touched[i].point;
      shares.desired[i] = result.force_target[i];
    }
    shares.reference_point = sim.objectPose().translation;
    if (options.end_share != 0 && all_touch) {
      // The fingers' desired shares: more at the two ends along x_r, less
      // between them (same sum; no share below min_share of the grip).
      int lo = -1, hi = -1, fingers = 0;
      double xlo = 0, xhi = 0;
      for (int f : plan.fingers) {
        if (std::size_t(f) == th) continue;
        ++fingers;
        const double x = plan.reference.col(0).dot(touched[std::size_t(f)].point);
        if (lo < 0 || x < xlo) {
          lo = f;
          xlo = x;
        }
        if (hi < 0 || x > xhi) {
          hi = f;
          xhi = x;
        }
      }
      const int inner = fingers - 2;  // between the two ends
      if (inner > 0 && lo != hi) {
        const double up = options.end_share * options.grip_force;
        const double down = std::min(2 * up / inner, (1 - options.min_share) * options.grip_force);
        for (int f : plan.fingers) {
          if (std::size_t(f) == th) continue;
          shares.desired[std::size_t(f)] = options.grip_force + ((f == lo || f == hi) ? down * inner / 2 : -down);
        }
      }
    }
    inhand::ForcePlannerOptions<double> o;
    o.type = inhand::ForcePlannerType::kGeneral;
    o.balance_weight = 1e4;  // a near-exact balance of the contacts as touched
    o.balance_moment = true;
    o.min_force_ratio = options.min_share;
    if (all_touch && inhand::planContactForces(o, shares, planned) == inhand::Status::kOk) {
      // Balance is homogeneous in the forces: scale the shares so that the
      // fingers grip with grip_force on average (the least-squares fit alone
      // also shrinks the whole grip where a moment is left).
      double finger_sum = 0;
      int fingers = 0;
      for (int f : plan.fingers)
        if (std::size_t(f) != th) {
          finger_sum += planned.target[std::size_t(f)];
          ++fingers;
        }
      const double scale = finger_sum > 0 ? fingers * options.grip_force / finger_sum : 1.0;
      for (int f : plan.fingers) result.force_target[std::size_t(f)] = scale * planned.target[std::size_t(f)];
    }
  }

  {
    double largest = 0;
    for (int f : plan.fingers) largest = std::max(largest, result.force_target[std::size_t(f)]);
    if (largest > options.max_finger_force && options.max_finger_force > 0) {
      result.squeeze_cut = options.max_finger_force / largest;
      for (int f : plan.fingers) result.force_target[std::size_t(f)] *= result.squeeze_cut;
    }
  }
  DataOf<Model> data(model);
  loop.runUntil(
      sim.time() + options.squeeze_time,
      [&](Cycle& c) {
        (void)inhand::forwardKinematics(model, data, c.q);
        for (int f : plan.fingers) {
          const std::size_t i = std::size_t(f);
          const Eigen::Vector3d point = c.truth[i].in_contact ? c.truth[i].point : plan.contact_point[i];
          (void)inhand::setContact(model, data, f, point);
        }
        (void)inhand::computeContactJacobians(model, data);
        for (int f : plan.fingers) {
          const std::size_t i = std::size_t(f);
          const Eigen::Vector3d n =
              c.truth[i].in_contact ? c.truth[i].normal : Eigen::Vector3d(-plan.contact_normal[i]);
          const double measured = c.truth[i].in_contact ? c.truth[i].normal_force : 0.0;
          const double error = (result.force_target[i] - measured) / result.force_target[i];
          const int o = model.fingerOffset(f), nj = model.fingers[i].numJoints();
          // A rigid contact turns a target change dq into a force change kp J^+T dq:
          // step the targets along J^T n so the force moves toward its share.
          const Eigen::VectorXd jn = data.finger[i].jacobian.transpose() * n;
          const double scale = jn.squaredNorm() > 0 ? 1.0 / jn.squaredNorm() : 0.0;
          q_target.segment(o, nj) += jn * (scale * options.force_gain * loop.period() * error);
        }
        if (plan.coupled) {  // one actuator per coupling: keep the split ratio
          SimActuation::JointVector v = q_target;
          (void)sim.actuation().project(v);
          q_target = v;
        }
        c.q_target = q_target;
      },
      0, log);
  if (!sim.error().empty()) {
    result.message = "simulation stopped while squeezing: " + sim.error();
    result.q_target = q_target;
    return result;
  }
  const auto contacts = sim.contacts();
  bool all_ok = true;
  Eigen::Vector3d finger_sum = Eigen::Vector3d::Zero(), net = Eigen::Vector3d::Zero();
  for (int f : plan.fingers) {
    const std::size_t i = std::size_t(f);
    result.force[i] = contacts[i].in_contact ? contacts[i].normal_force : 0.0;
    all_ok = all_ok && contacts[i].in_contact &&
             std::abs(result.force[i] - result.force_target[i]) < 0.2 * result.force_target[i];
    if (!contacts[i].in_contact) continue;
    net += contacts[i].normal_force * contacts[i].normal;
    if (i != th) finger_sum += contacts[i].normal;
  }
  if (contacts[th].in_contact) result.imbalance = oppositionImbalance(finger_sum, contacts[th].normal);
  result.net_normal_force = net.norm();
  result.q_target = q_target;
  result.ok = all_ok;
  if (!all_ok) result.message = "grip force not reached within the squeeze time";
  return result;
}

}  // namespace

GraspResult runGrasp(Engine& sim, ControlLoop& loop, const SimHand& hand, const GraspPlan& plan,
                     const GraspOptions& options, CsvLog* log) {
  GraspResult result;
  if (plan.ok && (plan.thumb < 0 || plan.thumb >= hand.model.numFingers())) {
    result.message = "the grasp plan names no thumb";
    return result;
  }
  return detail::withHandSize(hand.model,
                              [&](const auto& model) { return runGraspImpl(sim, loop, model, plan, options, log); });
}

}  // namespace inhand_sim
