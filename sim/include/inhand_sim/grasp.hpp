// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The paper's phase 0: choose where the object hovers and a pre-grasp
/// posture for its size, close the thumb and three fingers onto the frozen
/// object until contact is sensed, then squeeze to the desired grip force.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "inhand_sim/control_loop.hpp"
#include "inhand_sim/hands.hpp"

namespace inhand_sim {

/// Signed distance from @p point (palm frame) to the surface of the object
/// (negative inside) and, in @p normal, the outward unit normal of the nearest
/// surface (for a box and a cylinder: of the nearest face). Exact for the
/// sphere, cylinder and box; a first-order estimate for the ellipsoid.
double objectSignedDistance(const ObjectOptions& object, const Eigen::Vector3d& point,
                            Eigen::Vector3d* normal = nullptr);

/// The paper's reference frame in the palm frame for a grasp angle @p theta:
/// x_r = palm x, y_r = (0, cos theta, sin theta) (the contact normals, from the
/// thumb toward the fingers), z_r = x_r cross y_r.
Eigen::Matrix3d referenceRotation(double theta);

/// A grasp: where the object is, and the hand postures that reach it.
///
/// The paper grasps "with the thumb opposing three fingers" with "contact
/// normals roughly aligned to the y-axis of the world frame", the object's axes
/// parallel to that frame's. On the Shadow hand the thumb's workspace and the
/// fingers' pads only oppose along directions tilted from the palm's y toward
/// its z (theta ~ 1.1 rad, see docs/simulation.md), so the plan carries that
/// reference frame: its y is the grasp axis, the object is aligned with it, the
/// tasks (translate along y, rotate about x) are expressed in it, and gravity
/// defaults to its -z (the hand held so the normals are horizontal).
struct GraspPlan {
  bool ok = false;
  std::string message;                                      ///< Why planning failed (ok = false).
  Eigen::Matrix3d reference = Eigen::Matrix3d::Identity();  ///< Reference frame axes in the palm frame.
  inhand::Pose<double> object_pose;                         ///< Object pose during the grasp (palm frame).
  std::vector<int> fingers;                     ///< Fingers used (GraspHand::fingers); the others stay out of the way.
  int thumb = -1;                               ///< The finger opposing the others (GraspHand::thumb).
  std::vector<Eigen::Vector3d> contact_point;   ///< Planned contact point per finger (palm frame; 0 unused).
  std::vector<Eigen::Vector3d> contact_normal;  ///< Outward object normal there (unit; 0 unused).
  Eigen::VectorXd q_pregrasp;                   ///< Fingertips `approach` away from the surface, along the normals.
  Eigen::VectorXd q_contact;                    ///< Fingertip spheres touching the surface.
  /// Where closing ends for a finger that has not touched yet: its fingertip
  /// centre `approach` past the contact along the normal, by the IK from
  /// q_contact and within the joint limits (as near as they allow). Empty:
  /// runGrasp() extrapolates q_pregrasp -> q_contact instead.
  Eigen::VectorXd q_through;
  double joint_margin = 0;  ///< Smallest distance of q_contact to a joint limit [rad].
  double clearance = 0;     ///< Smallest distance of a non-fingertip link to the object [m].
  double approach = 0;      ///< Pre-grasp distance of the fingertips from the surface [m].
  /// Smallest singular value over the fingers' contact Jacobians at q_contact,
  /// each joint's column scaled down within GraspPlanOptions::dexterity_margin of a limit [m/rad].
  double dexterity = 0;
  /// Net force left by unit forces on the three fingers and the best thumb force
  /// along its normal (per unit grip force): 0 when the thumb's normal opposes
  /// the fingers' sum exactly.
  double imbalance = 0;
  /// Planned for the coupled hand (GraspPlanOptions::coupled): runGrasp() then
  /// keeps its targets in the split ratio.
  bool coupled = false;
  /// moveGraspPlan(): the fraction of the object's offset the plan was carried (0: as planned).
  double carried = 0;
  /// With GraspPlanOptions::task: the smallest joint margin over q_contact and
  /// the task's postures [rad], and the farthest a fingertip falls short of
  /// its carried target in them [m] (0 and joint_margin without a task).
  double task_margin = 0;
  double task_shortfall = 0;
  /// The thumb's contact shift along the fingers' line from their mean
  /// (GraspHand::thumb_x_shifts) [m]: 0 puts it on their midline.
  double thumb_shift = 0;
};

/// Options of planGrasp().
struct GraspPlanOptions {
  double approach = 0.015;         ///< Pre-grasp distance of the fingertips from the surface [m].
  double link_radius = 0.009;      ///< Radius of the links for the clearance check [m].
  double min_clearance = 0.002;    ///< Links (other than the fingertip pads) stay this far from the object [m].
  double dexterity_margin = 0.25;  ///< Joints closer than this to a limit count as partly lost for dexterity [rad].
  double tilt_penalty = 0.6;       ///< Score cost per radian of the normals' tilt from y.
  /// Score cost per unit of GraspPlan::imbalance beyond imbalance_tolerance:
  /// keeps the thumb opposite the fingers (without it the coupled hand's sphere
  /// grasp had an imbalance of 1.08 and the planner loaded RF with 6 N).
  double imbalance_penalty = 1.0;
  double imbalance_tolerance = 0.5;  ///< Imbalance that costs nothing (the ellipsoid's grasps: 0.30).
  /// Plan for the coupled hand: postures with the coupled joints in their
  /// split ratio (Shadow J1 = J2), found by the IK in actuated coordinates.
  bool coupled = false;
  /// The object displacements the task will ask for, relative to the planned
  /// pose and in the plan's reference frame (rotation about the object's
  /// centre). Each candidate's fingertips are carried with the object to each
  /// of them and the IK (within the limits) finds the posture there: the score
  /// then counts the smallest joint margin over q_contact and these postures in
  /// place of q_contact's alone, and task_shortfall_penalty per metre that a
  /// fingertip falls short. Empty (the default): the grasp ignores the task.
  std::vector<inhand::Pose<double>> task;
  double task_shortfall_penalty = 20;  ///< Score cost per metre of shortfall in the task's postures.
  /// Keep the thumb on the fingers' midline: search the thumb shift 0 alone,
  /// and the other shifts (planGrasp(): the hand's GraspHand::thumb_x_shifts;
  /// replanGrasp(): -5, 5 and 10 mm) only where no grasp is found with it. The friction centre of the balanced normal
  /// forces then lies under the object's centre, and the weight leaves no moment about the grasp axis for the contacts'
  /// friction to carry in torsion (a moment a compliant contact creeps under, unseen by the contacts' motion).
  bool thumb_midline = false;
};

/// Chooses an object pose and the thumb-opposing-three-fingers postures for
/// @p object (its pose is ignored): the contact normals lie in the palm's y-z
/// plane (fingers on the palm side, the thumb opposite), roughly along y. A
/// grid search over the object's position, the grasp angle and the finger
/// spread keeps the posture whose inverse kinematics (inhand's WDLS) converges,
/// whose links clear the object and the palm, and whose joints are farthest
/// from their limits. Deterministic.
GraspPlan planGrasp(const SimHand& hand, const ObjectOptions& object,
                    const GraspPlanOptions& options = GraspPlanOptions());

/// How much of the joints' range a plan keeps through a task (GraspPlan::task_margin, task_shortfall).
struct GraspTaskReach {
  double margin = 0;     ///< Smallest joint margin over q_contact and the task's postures [rad].
  double shortfall = 0;  ///< Farthest a fingertip falls short of its carried target [m].
};

/// @p plan's fingertips carried rigidly with the object to each displacement
/// of @p task (GraspPlanOptions::task), the IK's posture there from q_contact
/// within the limits, and what that leaves (the planner's task check, for any plan).
GraspTaskReach taskReach(const SimHand& hand, const GraspPlan& plan, const std::vector<inhand::Pose<double>>& task);

/// How far @p object (at its pose, palm frame) reaches past the palm's front
/// face y = @p palm_face_y toward the palm [m]: > 0 overlaps it, <= 0 clear.
double palmOverlap(const ObjectOptions& object, double palm_face_y);

/// Nearest the frozen object comes to the palm's face (placeForGrasp) [m].
constexpr double kPalmGap = 0.001;

/// Prepares @p config for @p plan: the object at the plan's pose, or @p offset
/// (in the plan's reference frame) off it, gravity (its magnitude kept) along
/// the reference frame's -z. An offset that would put the object closer than
/// kPalmGap to the palm's face (SimOptions::palm_face_y), or into it, moves it
/// back along palm -y to that gap (a plan keeps GraspPlanOptions::min_clearance).
/// With @p task (displacements from the placed pose as GraspPlanOptions::task
/// has them: reference frame, rotations about the object's centre) the object
/// keeps that gap in each of the task's poses too: it is moved back until the
/// nearest of them is kPalmGap from the face.
/// @return how far it was moved [m] (0: the offset as given).
double placeForGrasp(SimOptions& config, const GraspPlan& plan, const inhand::Pose<double>& offset = {},
                     const std::vector<inhand::Pose<double>>& task = {});

/// palmOverlap() of @p object at its pose and moved by each displacement of
/// @p task (in the frame @p reference, rotations about the object's centre):
/// the most any of these poses reaches past the palm's face [m].
double taskPalmOverlap(const ObjectOptions& object, double palm_face_y, const Eigen::Matrix3d& reference,
                       const std::vector<inhand::Pose<double>>& task);

/// A grasp planned for @p object where it is (its pose, e.g. the measured
/// pose of an object that is not where @p plan was planned), in @p plan's
/// reference frame (gravity stays along -z_r): planGrasp()'s search and score
/// (joint margin, clearance, dexterity, imbalance), over the contacts only —
/// the finger spread, the thumb's shift along x_r and where the fingers' and
/// the thumb's rays start along z_r — with
/// the IK starting from @p plan's postures. ok = false, with the reason, when
/// no candidate reaches the object with its links clear.
GraspPlan replanGrasp(const SimHand& hand, const GraspPlan& plan, const ObjectOptions& object,
                      const GraspPlanOptions& options = GraspPlanOptions());

/// @p plan carried with the object to where it is (@p object's pose, e.g. the
/// measured pose of an object that is not where the grasp was planned): the
/// planned contact points and normals move rigidly with the object, the
/// contact and pre-grasp postures are re-solved by the IK from the planned
/// ones, and the links are checked for clearance again. The grasp then
/// touches the object where it was planned to (its imbalance is the planned
/// one). Where the whole motion is out of reach (the plans work near the
/// joint limits), the largest of 3/4, 1/2 and 1/4 of it that is reachable is
/// carried (GraspPlan::carried says which). ok = false, with the reason, when
/// not even 1/4 is: a fingertip cannot reach its point or a link would hit
/// the object.
GraspPlan moveGraspPlan(const SimHand& hand, const GraspPlan& plan, const ObjectOptions& object,
                        const GraspPlanOptions& options = GraspPlanOptions());

/// Options of runGrasp().
struct GraspOptions {
  double grip_force = 1.0;    ///< Desired normal force per finger [N] (the thumb balances the three).
  double close_speed = 0.05;  ///< Fingertip approach speed [m/s].
  double squeeze_time = 1.0;  ///< Time to build up and settle the grip force [s].
  /// Squeeze loop: the contact point's target moves along the normal at
  /// force_gain times the relative force error [m/s].
  double force_gain = 0.05;
  double max_close_time = 1.0;  ///< Give up closing after this [s].
  /// Squeeze to shares that balance the net moment of the normal forces about
  /// the object's centre as well as their net force: inhand's general force
  /// planner with moments over the contacts as the fingers touched (true
  /// points and normals), then scaled so that the fingers' mean is
  /// grip_force. The experiment's controller then holds these shares as its
  /// desired forces. A thumb off the fingers' mean (the cylinder's plan: 1 cm
  /// along x_r) otherwise leaves a moment that the frozen object carries and
  /// the released one turns under until the forces find it (docs/results.md).
  /// false: every finger grip_force and the thumb their balance (the paper).
  bool balance_moment = true;
  /// With balance_moment: no share below this fraction of grip_force.
  double min_share = 0.25;
  /// The squeeze's largest force target at most this [N]: shares that would
  /// ask more of a finger are scaled down together (GraspResult::squeeze_cut).
  double max_finger_force = std::numeric_limits<double>::infinity();
  /// With balance_moment: the shares the balance starts from give the two
  /// outermost fingers along x_r (FF and RF) (1 + end_share) grip_force and
  /// the ones between them less, the same sum (0: grip_force each). Friction
  /// at the ends resists a turn about the grasp axis y_r with the longest lever.
  double end_share = 0.0;
};

/// Result of runGrasp().
struct GraspResult {
  bool ok = false;
  std::string message;               ///< What went wrong (ok = false).
  double contact_time = 0;           ///< When the last finger touched [s].
  std::vector<double> force;         ///< Final normal force per finger [N] (0 unused).
  std::vector<double> force_target;  ///< The squeeze loop's force per finger [N].
  /// The factor GraspOptions::max_finger_force put on the shares (1: none).
  double squeeze_cut = 1;
  Eigen::VectorXd q_target;  ///< Joint targets that hold this grip.
  /// GraspPlan::imbalance of the contacts as they are (true normals at the end
  /// of the squeeze): larger than planned when the object is not where the
  /// grasp was planned (an offset) [per unit grip force].
  double imbalance = 0;
  /// |sum f_i n_i| of the true normal forces at the end of the squeeze [N]:
  /// the net push of the normal forces, which friction must carry on top of
  /// the weight once the object is released.
  double net_normal_force = 0;
};

/// Phase 0 on a frozen object: sets the hand to the pre-grasp posture, closes
/// each finger along its approach line until it senses contact (it then
/// stops), and squeezes: the joint targets move along J^T of the planned
/// normals until every finger's measured normal force reaches its share —
/// grip_force for the fingers, the force that balances them (in the sense of
/// the planned normals) for the thumb. The object is frozen at the plan's pose
/// and stays frozen; release it with Engine::unfreezeObject(). Runs on
/// @p loop (phase 0, logged to @p log if given).
GraspResult runGrasp(Engine& sim, ControlLoop& loop, const SimHand& hand, const GraspPlan& plan,
                     const GraspOptions& options = GraspOptions(), CsvLog* log = nullptr);

}  // namespace inhand_sim
