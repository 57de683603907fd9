// The controller's building blocks, typed over float and double: SO(3)
// exp/log and the pose error, trajectories, the finger motion solver, both
// force planners, the composite P/PI controller and the state monitor.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "test_support.hpp"

namespace {

using inhand::Status;
using namespace inhand_test;

/// A tolerance for float or for double.
template <typename S>
double pick(double for_float, double for_double) {
  return std::is_same<S, float>::value ? for_float : for_double;
}

template <typename S>
class ControlParts : public ::testing::Test {
 protected:
  static double tol() { return pick<S>(2e-5, 1e-12); }
  static inhand::Pose<S> randomPose(std::mt19937& rng, double max_angle = 3.0) {
    std::uniform_real_distribution<double> a(-max_angle, max_angle);
    inhand::Pose<S> p;
    p.rotation = inhand::rotationAboutAxis<double>(randomUnitVector(rng), a(rng)).cast<S>();
    p.translation = (randomUnitVector(rng) * 0.05).cast<S>();
    return p;
  }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ControlParts, Scalars);

TYPED_TEST(ControlParts, ExpLogRoundTripIncludingSmallAndNearPiAngles) {
  using S = TypeParam;
  std::mt19937 rng(1);
  const double angles[] = {0.0, 1e-12, 1e-7, 1e-4, 0.1, 1.0, 2.0, 3.0, M_PI - 1e-3, M_PI - 1e-6, M_PI};
  for (int trial = 0; trial < 200; ++trial) {
    for (double angle : angles) {
      const Eigen::Vector3d axis = randomUnitVector(rng);
      const Eigen::Vector3d w = axis * angle;
      const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      const auto rs = inhand::expSO3<S>(w.cast<S>());
      EXPECT_LT((toDouble(rs) - r).cwiseAbs().maxCoeff(), 10 * this->tol());
      const Eigen::Vector3d back = toDouble(inhand::logSO3<S>(r.cast<S>()));
      // Near pi the log is defined up to the sign of the axis: compare rotations.
      const Eigen::Matrix3d rr =
          Eigen::AngleAxisd(back.norm(), back.norm() > 0 ? back.normalized() : axis).toRotationMatrix();
      const double tol = pick<S>(2e-3, 1e-8);  // the near-pi branch loses digits in float
      EXPECT_LT((rr - r).cwiseAbs().maxCoeff(), tol) << "angle " << angle;
      if (angle < 3.0) {
        EXPECT_LT((back - w).norm(), pick<S>(1e-5, 1e-10)) << "angle " << angle;
      }
    }
  }
}

TYPED_TEST(ControlParts, PoseErrorIdentities) {
  using S = TypeParam;
  std::mt19937 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const auto a = this->randomPose(rng);
    const auto e0 = inhand::poseError(a, a);
    EXPECT_LT(toDouble(e0.translation).norm() + toDouble(e0.rotation).norm(), this->tol() * 10);
    const Eigen::Vector3d w = randomUnitVector(rng) * std::uniform_real_distribution<double>(0, 3.0)(rng);
    inhand::Pose<S> b = a;
    b.rotation = inhand::expSO3<S>(w.cast<S>()) * a.rotation;
    b.translation = a.translation + (randomUnitVector(rng) * 0.01).cast<S>();
    const auto e = inhand::poseError(b, a);  // R_b = Exp(e.rotation) R_a
    EXPECT_LT((toDouble(e.rotation) - w).norm(), pick<S>(1e-4, 1e-10));
    EXPECT_LT((toDouble(e.translation) - toDouble(b.translation - a.translation)).norm(), this->tol());
    EXPECT_LT((toDouble(inhand::expSO3<S>(e.rotation) * a.rotation) - toDouble(b.rotation)).cwiseAbs().maxCoeff(),
              pick<S>(1e-5, 1e-12));
  }
  EXPECT_TRUE(inhand::isRotation<S>(inhand::Matrix3<S>::Identity()));
  inhand::Matrix3<S> bad = inhand::Matrix3<S>::Identity();
  bad(0, 0) = S(1.1);
  EXPECT_FALSE(inhand::isRotation<S>(bad));
  EXPECT_FALSE(inhand::isRotation<S>(inhand::Matrix3<S>(-inhand::Matrix3<S>::Identity())));
  // The default tolerance rejects a rotation scaled by 1 + 1e-4 (R^T R - I is
  // 2e-4 off) in double and by 1 + 1e-3 in float, and passes a rotation
  // rounded to float.
  const inhand::Matrix3<S> r = inhand::expSO3<S>(inhand::Vector3<S>(S(0.3), S(-1.2), S(2.0)));
  EXPECT_TRUE(inhand::isRotation<S>(r));
  EXPECT_FALSE(inhand::isRotation<S>(inhand::Matrix3<S>(r * S(pick<S>(1.001, 1.0001)))));
  EXPECT_FALSE(inhand::isRotation<S>(inhand::Matrix3<S>(r * S(pick<S>(0.999, 0.9999)))));
  EXPECT_TRUE(inhand::isRotation<S>(inhand::Matrix3<S>(r.template cast<float>().template cast<S>())));
  EXPECT_EQ(double(inhand::rotationTolerance<S>()),
            pick<S>(1000 * double(std::numeric_limits<float>::epsilon()), 1e-5));
}

TYPED_TEST(ControlParts, TrajectoriesAreSmoothAndReachTheirWaypoints) {
  using S = TypeParam;
  inhand::Pose<S> start;
  start.translation = inhand::Vector3<S>(S(0.03), S(-0.04), S(0.12));
  // The paper's reciprocating translation: +5 mm along y and back.
  const auto tr = inhand::reciprocatingTranslation<S>(start, S(1), inhand::Vector3<S>::UnitY(), S(0.005), S(1), S(0.5));
  EXPECT_NEAR(double(tr.duration()), 3.0, 1e-6);
  EXPECT_LT(toDouble(tr.evaluate(S(0.5)).pose.translation - start.translation).norm(), 1e-7);
  EXPECT_NEAR(double(tr.evaluate(S(2)).pose.translation.y() - start.translation.y()), 0.005, 1e-7);
  EXPECT_NEAR(double(tr.evaluate(S(1.5)).pose.translation.y() - start.translation.y()), 0.0025, 1e-7);
  EXPECT_NEAR(double(tr.evaluate(S(1.5)).linear_velocity.y()), 0.005 * 1.875, 1e-6);  // min-jerk peak 15/8
  EXPECT_LT(toDouble(tr.evaluate(S(10)).pose.translation - start.translation).norm(), 1e-7);
  // Velocity equals the derivative of the position (central differences), everywhere.
  for (double t = 0.9; t < 4.1; t += 0.01) {
    const double h = 1e-3;
    const Eigen::Vector3d fd =
        (toDouble(tr.evaluate(S(t + h)).pose.translation) - toDouble(tr.evaluate(S(t - h)).pose.translation)) / (2 * h);
    EXPECT_LT((fd - toDouble(tr.evaluate(S(t)).linear_velocity)).norm(), pick<S>(2e-4, 1e-6)) << "t " << t;
  }
  // Rotate and return about x through a pivot: the pivot stays, angle 0 -> -0.2 -> 0.
  const inhand::Vector3<S> pivot(S(0.03), S(-0.02), S(0.12));
  const auto rot = inhand::rotateAndReturn<S>(start, S(0), inhand::Vector3<S>::UnitX(), pivot, S(-0.2), S(1), S(0.5));
  const auto mid = rot.evaluate(S(1.2));
  EXPECT_NEAR(double(inhand::logSO3<S>(mid.pose.rotation).x()), -0.2, 1e-6);
  EXPECT_NEAR(double((mid.pose.translation - pivot).norm()), double((start.translation - pivot).norm()), 1e-6);
  EXPECT_LT(toDouble(rot.evaluate(S(5)).pose.translation - start.translation).norm(), 1e-6);
  for (double t = 0.01; t < 3; t += 0.01) {
    const double h = 1e-3;
    const auto a = rot.evaluate(S(t + h)), b = rot.evaluate(S(t - h)), c = rot.evaluate(S(t));
    const Eigen::Vector3d w_fd = toDouble(inhand::logSO3<S>(a.pose.rotation * b.pose.rotation.transpose())) / (2 * h);
    EXPECT_LT((w_fd - toDouble(c.angular_velocity)).norm(), pick<S>(2e-3, 1e-5)) << t;
    const Eigen::Vector3d v_fd = (toDouble(a.pose.translation) - toDouble(b.pose.translation)) / (2 * h);
    EXPECT_LT((v_fd - toDouble(c.linear_velocity)).norm(), pick<S>(2e-4, 1e-6)) << t;
  }
  // A general 6-DoF waypoint sequence.
  std::mt19937 rng(3);
  inhand::ObjectTrajectory<S> wp(start, S(0));
  std::vector<inhand::Pose<S>> poses;
  for (int k = 0; k < 5; ++k) {
    auto p = this->randomPose(rng, 0.3);
    poses.push_back(p);
    wp.moveTo(p, S(0.5));
  }
  for (int k = 0; k < 5; ++k) {
    const auto s = wp.evaluate(S(0.5 * (k + 1)));
    EXPECT_LT(toDouble(s.pose.translation - poses[std::size_t(k)].translation).norm(), 1e-6);
    EXPECT_LT(toDouble(s.pose.rotation - poses[std::size_t(k)].rotation).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TYPED_TEST(ControlParts, MicroManipulationTargetsAreARigidMotionOfTheContacts) {
  using S = TypeParam;
  std::mt19937 rng(4);
  inhand::FingerMotionOptions<S> unlimited;
  unlimited.max_linear_speed = S(1e9);
  unlimited.max_angular_speed = S(1e9);
  for (int trial = 0; trial < 100; ++trial) {
    const auto measured = this->randomPose(rng);
    inhand::Pose<S> desired = measured;
    desired.rotation = inhand::expSO3<S>((randomUnitVector(rng) * 0.05).cast<S>()) * measured.rotation;
    desired.translation += (randomUnitVector(rng) * 0.002).cast<S>();
    const auto step = inhand::objectStep(desired, measured, S(0.001), unlimited);
    EXPECT_FALSE(step.clipped);
    std::vector<Eigen::Vector3d> c, ct;
    for (int i = 0; i < 4; ++i) {
      c.push_back(toDouble(measured.translation) + randomUnitVector(rng) * 0.03);
      ct.push_back(toDouble(inhand::contactTarget<S>(c.back().cast<S>(), measured, step)));
    }
    // Same motion as the object: c* = T_d T_o^-1 c.
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d expected = toDouble(desired.act(measured.actInverse(c[std::size_t(i)].cast<S>())));
      EXPECT_LT((ct[std::size_t(i)] - expected).norm(), pick<S>(2e-6, 1e-14));
    }
    // Pairwise distances are preserved.
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        EXPECT_NEAR((ct[std::size_t(i)] - ct[std::size_t(j)]).norm(), (c[std::size_t(i)] - c[std::size_t(j)]).norm(),
                    pick<S>(2e-6, 1e-14));
  }
  // Clipping: a 1 cm error at 0.05 m/s and 1 ms becomes a 50 um step.
  inhand::Pose<S> a, b;
  b.translation = inhand::Vector3<S>(S(0.01), S(0), S(0));
  const auto step = inhand::objectStep(b, a, S(0.001), inhand::FingerMotionOptions<S>());
  EXPECT_TRUE(step.clipped);
  EXPECT_NEAR(double(step.translation.x()), 5e-5, 1e-9);
  // Finite poses so far apart that |error|^2 overflows: still clipped, along the error.
  const S big = std::numeric_limits<S>::max() / S(4);
  b.translation = inhand::Vector3<S>(big, big, S(0));
  const auto far = inhand::objectStep(b, a, S(0.001), inhand::FingerMotionOptions<S>());
  EXPECT_TRUE(far.clipped);
  EXPECT_NEAR(double(far.translation.norm()), 5e-5, 1e-9);
  EXPECT_NEAR(double(far.translation.x()), double(far.translation.y()), 1e-9);
  // Beyond overflow (an Inf error): no motion at all.
  b.translation = inhand::Vector3<S>(std::numeric_limits<S>::max(), S(0), S(0));
  a.translation = inhand::Vector3<S>(-std::numeric_limits<S>::max(), S(0), S(0));
  const auto inf = inhand::objectStep(b, a, S(0.001), inhand::FingerMotionOptions<S>());
  EXPECT_TRUE(inf.clipped);
  EXPECT_TRUE(inf.translation.allFinite());
  EXPECT_EQ(double(inf.translation.norm()), 0.0);
}

TYPED_TEST(ControlParts, ForcePlannersBalanceAndAgreeOnCollinearNormals) {
  using S = TypeParam;
  inhand::ForcePlanInput<S, 5> plan;
  inhand::ForcePlanResult<S, 5> plan_out;
  // The paper's grasp: three fingers push along -y, the thumb (index 4) along +y.
  for (int i = 0; i < 5; ++i) {
    plan.active[std::size_t(i)] = i != 3;
    plan.normal[std::size_t(i)] = inhand::Vector3<S>(S(0), i == 4 ? S(1) : S(-1), S(0));
    plan.desired[std::size_t(i)] = S(1);
  }
  inhand::ForcePlannerOptions<S> paper;
  paper.type = inhand::ForcePlannerType::kOpposing;
  paper.opposing_finger = 4;
  ASSERT_EQ(inhand::planContactForces(paper, plan, plan_out), Status::kOk);
  EXPECT_NEAR(double(plan_out.target[4]), 3.0, 1e-6);
  EXPECT_NEAR(double(plan_out.target[0]), 1.0, 1e-6);
  EXPECT_EQ(double(plan_out.target[3]), 0.0);
  EXPECT_LT(toDouble(plan_out.residual_force).norm(), 1e-6);
  inhand::ForcePlannerOptions<S> general = paper;
  general.type = inhand::ForcePlannerType::kGeneral;
  general.balance_weight = S(1e4);  // near exact: the paper's targets to 1e-3
  ASSERT_EQ(inhand::planContactForces(general, plan, plan_out), Status::kOk);
  EXPECT_NEAR(double(plan_out.target[4]), 3.0, 1e-3);
  EXPECT_NEAR(double(plan_out.target[1]), 1.0, 1e-3);
  EXPECT_LT(toDouble(plan_out.residual_force).norm(), 1e-3);
  // Where the targets sit: the fingers on their lower bound (their desired
  // force), the thumb between its bounds, the contact without force at 0.
  // Planned again from that warm start, and from an invalid one: the same targets.
  const std::array<int, 5> where{-1, -1, -1, 0, 0};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(plan_out.bound[i], where[i]) << i;
  const auto cold = plan_out.target;
  ASSERT_EQ(inhand::planContactForces(general, plan, plan_out), Status::kOk);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(double(plan_out.target[i]), double(cold[i])) << i;
  for (auto& b : plan_out.bound) b = 9;
  ASSERT_EQ(inhand::planContactForces(general, plan, plan_out), Status::kOk);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(double(plan_out.target[i]), double(cold[i])) << i;
    EXPECT_EQ(plan_out.bound[i], where[i]) << i;
  }
  ASSERT_EQ(inhand::planContactForces(paper, plan, plan_out), Status::kOk);  // no box QP: no bounds
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(plan_out.bound[i], 0) << i;

  // Arbitrary normals (three contacts around an object): zero resultant, f >= f_min, as close as possible.
  std::mt19937 rng(5);
  int solved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    inhand::ForcePlanInput<S, 5> p;
    inhand::ForcePlanResult<S, 5> p_out;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) {
      p.active[std::size_t(i)] = true;
      const Eigen::Vector3d n = randomUnitVector(rng);
      p.normal[std::size_t(i)] = n.cast<S>();
      p.desired[std::size_t(i)] = S(0.5 + 0.25 * i);
      p.point[std::size_t(i)] = (-n * 0.03).cast<S>();  // on a sphere of 3 cm about the origin
      sum += n;
    }
    // Balanced forces exist only if 0 is in the cone of the normals; check with a brute-force LP-free test:
    inhand::ForcePlannerOptions<S> o;
    o.type = inhand::ForcePlannerType::kGeneral;
    o.balance_weight = S(1e4);  // a near-exact balance where one exists (the KKT check below)
    o.min_force_ratio = S(0);
    o.min_force = S(0.1);
    o.max_force = S(50);
    o.balance_moment = true;
    ASSERT_EQ(inhand::planContactForces(o, p, p_out), Status::kOk);
    for (int i = 0; i < 4; ++i) {
      EXPECT_GE(double(p_out.target[std::size_t(i)]), 0.1 - 1e-6);
      EXPECT_LE(double(p_out.target[std::size_t(i)]), 50 + 1e-6);
    }
    // Normals through the centre: moments vanish identically.
    EXPECT_LT(toDouble(p_out.residual_moment).norm(), 1e-5);
    if (toDouble(p_out.residual_force).norm() < 1e-2) ++solved;
    // KKT check: no feasible direction improves the objective (projected gradient ~ 0).
    const double rho = double(o.balance_weight);
    Eigen::MatrixXd a(3, 4);
    Eigen::VectorXd f(4), fd(4);
    for (int i = 0; i < 4; ++i) {
      a.col(i) = toDouble(p.normal[std::size_t(i)]);
      f[i] = double(p_out.target[std::size_t(i)]);
      fd[i] = double(p.desired[std::size_t(i)]);
    }
    const Eigen::VectorXd g = (f - fd) + rho * a.transpose() * (a * f);
    for (int i = 0; i < 4; ++i) {
      const bool at_lo = f[i] <= 0.1 + 1e-6, at_hi = f[i] >= 50 - 1e-6;
      const double scale = pick<S>(5e-1, 1e-6);
      if (!at_lo && !at_hi) {
        EXPECT_NEAR(g[i], 0.0, scale) << "trial " << trial;
      }
      if (at_lo) {
        EXPECT_GE(g[i], -scale);
      }
      if (at_hi) {
        EXPECT_LE(g[i], scale);
      }
    }
  }
  EXPECT_GT(solved, 15);  // ~1/8 of random 4-normal sets admit a balance (Wendel); those are solved

  // Fewer than two contacts, and a missing opposing finger.
  inhand::ForcePlanInput<S, 5> one;
  inhand::ForcePlanResult<S, 5> one_out;
  one.active[0] = true;
  one.desired[0] = S(1);
  one.normal[0] = inhand::Vector3<S>::UnitY();
  EXPECT_EQ(inhand::planContactForces(paper, one, one_out), Status::kInactive);
  one.active[1] = true;
  one.desired[1] = S(1);
  one.normal[1] = -inhand::Vector3<S>::UnitY();
  EXPECT_EQ(inhand::planContactForces(paper, one, one_out), Status::kInvalidParameter);  // thumb (4) not in contact
  auto bad = general;
  bad.balance_weight = S(-1);
  EXPECT_EQ(inhand::planContactForces(bad, plan, plan_out), Status::kInvalidParameter);
}

TYPED_TEST(ControlParts, ForcePlannersMeetAGivenResultant) {
  using S = TypeParam;
  // The paper's grasp (three fingers along -y, the thumb along +y) and a
  // load to carry: a resultant r pushing the object along +y, then along -y.
  inhand::ForcePlanInput<S, 5> plan;
  inhand::ForcePlanResult<S, 5> plan_out;
  for (int i = 0; i < 5; ++i) {
    plan.active[std::size_t(i)] = i != 3;
    plan.normal[std::size_t(i)] = inhand::Vector3<S>(S(0.1) * S(i - 2), i == 4 ? S(1) : S(-1), S(0)).normalized();
    plan.desired[std::size_t(i)] = S(1);
  }
  inhand::ForcePlannerOptions<S> paper;
  paper.type = inhand::ForcePlannerType::kOpposing;
  paper.opposing_finger = 4;
  inhand::ForcePlannerOptions<S> general = paper;
  general.type = inhand::ForcePlannerType::kGeneral;
  general.balance_weight = S(1e6);
  const auto sum = [&](const inhand::ForcePlanInput<S, 5>& p, const inhand::ForcePlanResult<S, 5>& p_out) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int i = 0; i < 5; ++i)
      if (p.active[std::size_t(i)])
        f += double(p_out.target[std::size_t(i)]) * Eigen::Vector3d(toDouble(p.normal[std::size_t(i)]));
    return f;
  };
  const auto residual = [&] { return Eigen::Vector3d(toDouble(plan_out.residual_force)); };
  // Zero first: the thumb carries the others.
  ASSERT_EQ(inhand::planContactForces(paper, plan, plan_out), Status::kOk);
  const double thumb0 = double(plan_out.target[4]);
  plan.resultant = inhand::Vector3<S>(S(0), S(2), S(0));
  ASSERT_EQ(inhand::planContactForces(paper, plan, plan_out), Status::kOk);
  // The paper's planner adds r along the thumb's normal to the thumb alone.
  EXPECT_NEAR(double(plan_out.target[4]), thumb0 + 2 * double(plan.normal[4].y()), 1e-5);
  EXPECT_NEAR(double(plan_out.target[0]), 1.0, 1e-6);
  const Eigen::Vector3d n_thumb(toDouble(plan.normal[4]));
  EXPECT_NEAR(sum(plan, plan_out).dot(n_thumb), 2 * n_thumb.y(), 1e-5) << "balanced along the thumb's normal";
  EXPECT_NEAR(residual().dot(n_thumb), 0.0, 1e-5) << "the residual is sum - r";
  // The general one meets any r the normals can make with f >= f_d: r = sum
  // f*_i n_i for a feasible f*, first with the thumb pushing harder, then the fingers.
  const auto resultantOf = [&](std::initializer_list<double> f_star) {
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    int i = 0;
    for (double f : f_star) {
      r += f * Eigen::Vector3d(toDouble(plan.normal[std::size_t(i == 3 ? 4 : i)]));
      ++i;
    }
    return r;
  };
  for (const Eigen::Vector3d& r : {resultantOf({1.5, 1.2, 1.0, 5.0}), resultantOf({2.0, 1.5, 2.0, 1.0})}) {
    plan.resultant = r.cast<S>();
    ASSERT_EQ(inhand::planContactForces(general, plan, plan_out), Status::kOk);
    EXPECT_LT((sum(plan, plan_out) - r).norm(), pick<S>(2e-2, 1e-4));
    EXPECT_LT(residual().norm(), pick<S>(2e-2, 1e-4));
    for (int i : {0, 1, 2, 4}) EXPECT_GE(double(plan_out.target[std::size_t(i)]), 1.0 - 1e-6);
  }
  EXPECT_GT(double(plan_out.target[0] + plan_out.target[1] + plan_out.target[2]), 4.0) << "the fingers push harder";
  // A resultant no normal force can make (along z, every normal in x-y):
  // the planner gets as close as it can, and says how far it is.
  plan.resultant = inhand::Vector3<S>(S(0), S(0), S(1));
  ASSERT_EQ(inhand::planContactForces(general, plan, plan_out), Status::kOk);
  EXPECT_NEAR(residual().z(), -1.0, 1e-5);
  // Not finite: rejected, the desired forces, the residual is the plain sum.
  plan.resultant = inhand::Vector3<S>(std::numeric_limits<S>::quiet_NaN(), S(0), S(0));
  for (const auto& o : {paper, general}) {
    EXPECT_EQ(inhand::planContactForces(o, plan, plan_out), Status::kInvalidParameter);
    for (int i : {0, 1, 2, 4}) EXPECT_EQ(double(plan_out.target[std::size_t(i)]), 1.0);
    EXPECT_TRUE(residual().allFinite());
    EXPECT_LT((residual() - sum(plan, plan_out)).norm(), 1e-6);
  }
}

// A feed-forward velocity is added to the position part at gain 1 (kPp acts
// on the target's offset only); the force part and the integral do not see it.
TYPED_TEST(ControlParts, CompositeControllerAddsTheFeedForwardToThePositionPart) {
  using S = TypeParam;
  inhand::CompositeGains<S> g;
  g.kPp = S(0.3);
  const inhand::Vector3<S> c(S(0), S(0), S(0)), ct(S(1e-5), S(0), S(0)), n(S(0), S(1), S(0));
  const inhand::Vector3<S> ff(S(0.002), S(-0.001), S(0.004));
  const S dt = S(0.001);
  inhand::CompositeState<S> st0, st1;
  const auto without = inhand::compositeControl<S>(g, c, ct, n, S(1.0), S(0.5), dt, st0);
  const auto with = inhand::compositeControl<S>(g, c, ct, n, S(1.0), S(0.5), dt, st1, ff);
  EXPECT_NEAR(double(without.position_part.x()), 0.3 * 0.01, 1e-6);
  EXPECT_LT(toDouble(with.position_part - without.position_part - ff).norm(), 1e-6);
  EXPECT_LT(toDouble(with.force_part - without.force_part).norm(), 1e-9);
  EXPECT_EQ(double(st1.integral), double(st0.integral));
  EXPECT_LT(toDouble(with.total - with.position_part - with.force_part).norm(), 1e-9);
}

TYPED_TEST(ControlParts, CompositeControllerSumsPartsAndLimitsItsIntegral) {
  using S = TypeParam;
  inhand::CompositeGains<S> g;
  g.kPp = S(1);
  g.kPf = S(0.02);
  g.kIf = S(0.2);
  g.max_force_speed = S(0.05);
  inhand::CompositeState<S> st;
  const inhand::Vector3<S> c(S(0), S(0), S(0)), ct(S(1e-5), S(0), S(0)), n(S(0), S(1), S(0));
  const S dt = S(0.001);
  auto v = inhand::compositeControl<S>(g, c, ct, n, S(1.0), S(0.5), dt, st);
  EXPECT_NEAR(double(v.position_part.x()), 0.01, 1e-6);
  EXPECT_NEAR(double(v.force_error), 0.5, 1e-6);
  EXPECT_NEAR(double(st.integral), 0.5 * 0.001, 1e-8);
  EXPECT_NEAR(double(v.force_part.y()), 0.02 * 0.5 + 0.2 * 0.0005, 1e-7);  // deficit pushes along +n
  EXPECT_LT(toDouble(v.total - v.position_part - v.force_part).norm(), 1e-9);
  // A surplus pulls back along -n.
  st.reset();
  v = inhand::compositeControl<S>(g, c, c, n, S(1.0), S(2.0), dt, st);
  EXPECT_LT(double(v.force_part.y()), 0.0);
  // Constant error: the integral grows linearly until the output saturates, then stops (anti-windup).
  st.reset();
  double last_integral = 0;
  for (int k = 0; k < 100000; ++k) {
    v = inhand::compositeControl<S>(g, c, c, n, S(10.0), S(0.0), dt, st);
    EXPECT_LE(std::abs(double(v.force_part.y())), 0.05 + 1e-7);
    last_integral = double(st.integral);
  }
  EXPECT_TRUE(v.saturated);
  EXPECT_LE(std::abs(last_integral) * 0.2, 0.05 + 1e-6);
  // When the error reverses, the output leaves saturation at once (no wound-up integral to unwind).
  v = inhand::compositeControl<S>(g, c, c, n, S(0.0), S(1.0), dt, st);
  EXPECT_LT(double(v.force_part.y()), 0.05 - 0.02 * 1.0 + 1e-6);
}

TYPED_TEST(ControlParts, StateMonitorFlagsLimitsAndSingularities) {
  using S = TypeParam;
  const auto model = inhand::shadowHand<S>();
  inhand::WdlsResult<S, 3> ik;
  ik.singular_values = inhand::Vector3<S>(S(0.1), S(0.05), S(0.02));
  ik.manipulability = S(1e-4);
  inhand::StateMonitorOptions<S> opt;
  inhand::FingerMonitor<S> m;
  Eigen::Matrix<S, 4, 1> q(S(0), S(0.5), S(0.5), S(0.5));
  inhand::monitorFinger(model.fingers[0], q, true, ik, opt, m);
  EXPECT_FALSE(m.limit_near);
  EXPECT_NEAR(double(m.joint_limit_distance), 0.349066, 1e-6);  // FFJ4 at 0: 20 deg from each limit
  q[3] = S(1.55);                                               // FFJ1 near 90 deg
  inhand::monitorFinger(model.fingers[0], q, true, ik, opt, m);
  EXPECT_TRUE(m.limit_near);
  EXPECT_EQ(m.closest_joint, 3);
  q[3] = S(0.5);
  ik.singular_values[2] = S(0.001);
  inhand::monitorFinger(model.fingers[0], q, true, ik, opt, m);
  EXPECT_TRUE(m.limit_near);
  inhand::monitorFinger(model.fingers[0], q, false, ik, opt, m);
  EXPECT_FALSE(m.limit_near) << "singularity only matters in contact";
  EXPECT_FALSE(m.in_contact);
}

}  // namespace
