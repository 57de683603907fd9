// Object-state estimation: the rigid motion of the contacts (three or more,
// and two with the rotation about their line from the fingertips), delayed
// camera frames fused at their stamp and carried to now, stale and rejected
// frames, and degenerate contacts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "test_support.hpp"

namespace {

using inhand::kFlagPoseFrameRejected;
using inhand::kFlagPoseFrameStale;

template <typename S>
class ObjectEstimation : public ::testing::Test {
 protected:
  using V3 = inhand::Vector3<S>;
  using P = inhand::Pose<S>;
  static constexpr int kHistory = 16;
  inhand::ShadowHandModel<S> model = inhand::shadowHand<S>();
  inhand::HandData<S, 5, 5> data{model};
  inhand::ObjectEstimationOptions<S> options;
  inhand::ObjectEstimateState<S, 5, kHistory> state;
  P truth;                   // the object pose in R
  std::vector<V3> local;     // contact points in the object frame
  std::vector<P> tip_local;  // distal link poses in the object frame
  int contacts = 5;          // fingers 0 .. contacts - 1 touch the object
  P pose_out;
  std::vector<P> past;  // truth at each cycle k (time k ms)

  ObjectEstimation() {
    EXPECT_EQ(inhand::forwardKinematics(model, data, model.neutralConfiguration()), inhand::Status::kOk);
    truth.translation = V3(S(0.02), S(-0.05), S(0.3));
    truth.rotation = inhand::expSO3<S>(V3(S(0.3), S(0.1), S(-0.2)));
    const double pts[5][3] = {
        {0.03, 0, 0}, {-0.02, 0.025, 0}, {0, -0.02, 0.015}, {0.01, 0.01, -0.03}, {-0.01, -0.01, 0.02}};
    for (int f = 0; f < 5; ++f) {
      local.emplace_back(S(pts[f][0]), S(pts[f][1]), S(pts[f][2]));
      P t;
      t.rotation = inhand::expSO3<S>(V3(S(0.2 * f), S(-0.4), S(0.1 * f)));
      t.translation = local.back() * S(1.3);
      tip_local.push_back(t);
    }
  }
  /// The hand's contacts and distal links on the object at `truth`.
  void place() {
    for (int f = 0; f < 5; ++f) {
      auto& fd = data.finger[std::size_t(f)];
      fd.in_contact = f < contacts;
      fd.contact_point = truth.act(local[std::size_t(f)]);
      fd.link.back() = truth * tip_local[std::size_t(f)];
    }
  }
  std::uint32_t cycle(int k, const P& frame, S stamp, bool has) {
    place();
    if (past.size() <= std::size_t(k)) past.resize(std::size_t(k) + 1);
    past[std::size_t(k)] = truth;
    return inhand::updateObjectEstimate(options, data, time(k), frame, stamp, has, state, pose_out);
  }
  std::uint32_t exact(int k) { return cycle(k, truth, std::numeric_limits<S>::quiet_NaN(), true); }
  std::uint32_t none(int k) { return cycle(k, truth, std::numeric_limits<S>::quiet_NaN(), false); }
  std::uint32_t frame(int k, const P& pose, int stamp_cycle) { return cycle(k, pose, time(stamp_cycle), true); }
  static S time(int k) { return S(0.001) * S(k); }
  /// One cycle of a steady twist of the object.
  void move(double scale = 1) {
    P d;
    d.rotation = inhand::expSO3<S>(V3(S(0.3e-3 * scale), S(-0.5e-3 * scale), S(0.2e-3 * scale)));
    d.translation = V3(S(20e-6 * scale), S(-10e-6 * scale), S(15e-6 * scale));
    truth = d * truth;
  }
  static double distance(const P& a, const P& b) { return double((a.translation - b.translation).norm()); }
  static double angle(const P& a, const P& b) {
    return double(inhand::logSO3<S>(inhand::Matrix3<S>(a.rotation * b.rotation.transpose())).norm());
  }
  void expectNear(const P& a, const P& b, double tol) {
    EXPECT_LT(distance(a, b), tol);
    EXPECT_LT(angle(a, b), tol / 0.05);  // rotation error at a 5 cm lever arm
  }
  bool finite() const { return inhand::allFinite(pose_out.translation) && inhand::allFinite(pose_out.rotation); }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ObjectEstimation, Scalars);

// Three, four and five contacts moved by one large rigid motion: the motion
// and the estimate carried by it are exact.
TYPED_TEST(ObjectEstimation, RecoversTheRigidMotionOfThreeOrMoreContacts) {
  using S = TypeParam;
  const double tol = 10 * inhand_test::Tol<S>::kExact;
  // Both kinds of points (the contacts and the fingertips move rigidly here).
  for (const auto points : {inhand::ContactMotionPoints::kFingertipPoints, inhand::ContactMotionPoints::kContactPoints})
    for (int n = 3; n <= 5; ++n) {
      this->options.points = points;
      this->state.reset();
      this->contacts = n;
      EXPECT_EQ(this->exact(0), 0u);
      const auto before = this->truth;
      inhand::Pose<S> m;
      m.rotation = inhand::expSO3<S>(inhand::Vector3<S>(S(0.2), S(-0.3), S(0.25)));
      m.translation = inhand::Vector3<S>(S(0.01), S(0.02), S(-0.005));
      this->truth = m * this->truth;
      EXPECT_EQ(this->none(1), 0u);
      this->expectNear(this->pose_out, this->truth, tol);
      const auto& sample = this->state.history[0];
      EXPECT_LT(this->angle(sample.motion, m), tol / 0.05) << n;
      EXPECT_LT(double((sample.motion.translation - m.translation).norm()), tol) << n;
      this->truth = before;
    }
}

// Two contacts: the motion of the points is recovered; the rotation about
// their line comes from the fingertips (which here turn with the object, so
// the whole motion is recovered) or, with twist_from_fingertips off, is none.
TYPED_TEST(ObjectEstimation, TwoContactsRecoverWhatIsObservable) {
  using S = TypeParam;
  const double tol = 10 * inhand_test::Tol<S>::kExact;
  this->contacts = 2;
  for (const bool twist : {true, false}) {
    this->options.twist_from_fingertips = twist;
    this->state.reset();
    EXPECT_EQ(this->exact(0), 0u);
    const auto before = this->truth;
    inhand::Pose<S> m;
    m.rotation = inhand::expSO3<S>(inhand::Vector3<S>(S(0.1), S(0.15), S(-0.1)));
    m.translation = inhand::Vector3<S>(S(0.004), S(-0.003), S(0.002));
    this->truth = m * this->truth;
    EXPECT_EQ(this->none(1), 0u);
    const auto& motion = this->state.history[0].motion;
    for (int f = 0; f < 2; ++f) {  // the points move exactly
      const auto a = before.act(this->local[std::size_t(f)]);
      EXPECT_LT(double((motion.act(a) - m.act(a)).norm()), tol) << twist;
    }
    const inhand::Vector3<S> line = (this->local[1] - this->local[0]).normalized();
    const inhand::Vector3<S> line_r = this->truth.rotation * line;
    const inhand::Vector3<S> turn = inhand::logSO3<S>(inhand::Matrix3<S>(motion.rotation * m.rotation.transpose()));
    if (twist) {
      this->expectNear(this->pose_out, this->truth, tol);
    } else {  // off by a rotation about the line, that of m about it
      EXPECT_LT(double((turn - line_r * line_r.dot(turn)).norm()), tol / 0.05);
      EXPECT_GT(double(line_r.dot(turn) * line_r.dot(turn)), 1e-4);
    }
    this->truth = before;
  }
}

// The object turns while the fingertips only translate (they roll on it:
// each fingertip's material point at its contact moves with the object, its
// other points do not), and the tactile points carry 8 mm of white noise.
// Noisy lever arms shrink the rotation the fit sees (errors in variables);
// point_smoothing averages the noise out in the fingertips' frames, so the
// default sees the rotation whole.
TYPED_TEST(ObjectEstimation, NoisyContactPointsDoNotShrinkTheRotationSeen) {
  using S = TypeParam;
  using V3 = inhand::Vector3<S>;
  const V3 omega(S(0.3), S(-0.2), S(0.25));  // [rad/s]
  const auto turned = [&](double smoothing) {
    this->options.point_smoothing = S(smoothing);
    this->state.reset();
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.008);
    inhand::Pose<S> object = this->truth;
    std::vector<inhand::Pose<S>> tips;
    for (int f = 0; f < 5; ++f) tips.push_back(object * this->tip_local[std::size_t(f)]);
    const int cycles = 2000;
    for (int k = 0; k <= cycles; ++k) {
      for (int f = 0; f < 5; ++f) {
        auto& fd = this->data.finger[std::size_t(f)];
        fd.in_contact = true;
        const V3 contact = object.act(this->local[std::size_t(f)]);
        fd.contact_point = contact + V3(S(noise(rng)), S(noise(rng)), S(noise(rng)));
        fd.link.back() = tips[std::size_t(f)];
      }
      const S nan = std::numeric_limits<S>::quiet_NaN();
      EXPECT_EQ(inhand::updateObjectEstimate(this->options, this->data, this->time(k), object, nan, k == 0, this->state,
                                             this->pose_out),
                0u);
      inhand::Pose<S> d;  // one cycle of the turn about the object's centre
      d.rotation = inhand::expSO3<S>(V3(omega * S(0.001)));
      d.translation = object.translation - d.rotation * object.translation;
      for (int f = 0; f < 5; ++f) {  // each tip moves with its contact point, without turning
        const V3 contact = object.act(this->local[std::size_t(f)]);
        tips[std::size_t(f)].translation += d.act(contact) - contact;
      }
      object = d * object;
    }
    // The turn seen over the run, along the true one's axis, as a share of it.
    const V3 seen = inhand::logSO3<S>(inhand::Matrix3<S>(this->pose_out.rotation * this->truth.rotation.transpose()));
    const V3 whole = omega * S(0.001 * cycles);
    return double(seen.dot(whole) / whole.squaredNorm());
  };
  const double raw = turned(1.0);
  const double smoothed = turned(double(inhand::ObjectEstimationOptions<S>().point_smoothing));
  EXPECT_LT(raw, 0.93) << "the noise shrinks the rotation seen (by ~10 % here)";
  EXPECT_GT(smoothed, 0.99);
  EXPECT_LT(smoothed, 1.01);
}

// A frame of the exact pose 12 cycles late: the estimate at its stamp is
// replaced by it and the contact motions since are re-applied, so the
// estimate is the truth now — from no estimate at all and from a wrong one.
TYPED_TEST(ObjectEstimation, DelayedFrameIsFusedAndCarriedToNow) {
  using S = TypeParam;
  const double tol = 100 * inhand_test::Tol<S>::kExact;
  this->options.gain = S(1);  // the frame replaces the estimate at its stamp
  for (const bool wrong_start : {false, true}) {
    this->state.reset();
    this->past.clear();
    this->truth.translation = inhand::Vector3<S>(S(0.02), S(-0.05), S(0.3));
    if (wrong_start) {
      auto wrong = this->truth;
      wrong.translation += inhand::Vector3<S>(S(0.005), S(0), S(-0.003));
      EXPECT_EQ(this->cycle(0, wrong, std::numeric_limits<S>::quiet_NaN(), true), 0u);
    } else {
      EXPECT_EQ(this->none(0), 0u);
      EXPECT_FALSE(this->state.valid);
      EXPECT_TRUE(std::isnan(double(this->pose_out.translation.x())));
    }
    for (int k = 1; k < 20; ++k) {
      this->move();
      EXPECT_EQ(this->none(k), 0u);
    }
    this->move();
    const auto at_stamp = this->past[8];
    EXPECT_EQ(this->frame(20, at_stamp, 8), 0u);
    EXPECT_TRUE(this->state.valid);
    this->expectNear(this->pose_out, this->truth, tol);
    for (int k = 21; k < 30; ++k) {  // and follows on
      this->move();
      EXPECT_EQ(this->none(k), 0u);
    }
    this->expectNear(this->pose_out, this->truth, tol);
  }
}

// With gain 1/2 the estimate at the stamp goes half way to the frame.
TYPED_TEST(ObjectEstimation, GainBlendsTheFrame) {
  using S = TypeParam;
  this->options.gain = S(0.5);
  EXPECT_EQ(this->exact(0), 0u);
  auto off = this->truth;
  off.translation += inhand::Vector3<S>(S(0.004), S(0), S(0));
  off.rotation = inhand::expSO3<S>(inhand::Vector3<S>(S(0), S(0), S(0.1))) * off.rotation;
  EXPECT_EQ(this->none(1), 0u);
  EXPECT_EQ(this->frame(2, off, 1), 0u);
  EXPECT_NEAR(this->distance(this->pose_out, this->truth), 0.002, 1e-6);
  EXPECT_NEAR(this->angle(this->pose_out, this->truth), 0.05, 1e-5);
}

// Without an exact pose the estimate is made of frames alone: it starts as
// their running mean (the n-th frame taken with share 1/n while that is more
// than the gain), then blends each with the gain.
TYPED_TEST(ObjectEstimation, AnEstimateOfFramesAloneStartsAsTheirMean) {
  using S = TypeParam;
  using V3 = inhand::Vector3<S>;
  EXPECT_EQ(this->none(0), 0u);
  const double offsets[] = {0.004, -0.002, 0.001, 0.003};
  double sum = 0;
  int k = 1;
  for (int n = 1; n <= 4; ++n, ++k) {
    auto off = this->truth;
    off.translation += V3(S(offsets[n - 1]), S(0), S(0));
    EXPECT_EQ(this->frame(k, off, k - 1), 0u);
    sum += offsets[n - 1];
    EXPECT_NEAR(double(this->pose_out.translation.x() - this->truth.translation.x()), sum / n, 1e-6) << n;
  }
  // Frame 11 on: the gain (0.1), not 1/11.
  for (int n = 5; n <= 10; ++n, ++k) EXPECT_EQ(this->frame(k, this->truth, k - 1), 0u);
  const double before = double(this->pose_out.translation.x() - this->truth.translation.x());
  auto off = this->truth;
  off.translation += V3(S(0.01), S(0), S(0));
  EXPECT_EQ(this->frame(k, off, k - 1), 0u);
  EXPECT_NEAR(double(this->pose_out.translation.x() - this->truth.translation.x()), before + 0.1 * (0.01 - before),
              1e-6);
}

// Frames older than the history, or than the last exact pose, are stale; a
// NaN, a non-rotation, a stamp in the future and an outlier are rejected.
// Each is flagged and leaves the estimate as propagated; outliers in a row
// finally replace it.
TYPED_TEST(ObjectEstimation, StaleAndRejectedFramesAreFlaggedAndIgnored) {
  using S = TypeParam;
  using P = inhand::Pose<S>;
  EXPECT_EQ(this->exact(0), 0u);
  int k = 1;
  for (; k <= this->kHistory + 5; ++k) {
    this->move();
    EXPECT_EQ(this->none(k), 0u);
  }
  const P held = this->state.pose;
  const auto expectUnchanged = [&](std::uint32_t flags, std::uint32_t want, const char* what) {
    EXPECT_EQ(flags, want) << what;
    EXPECT_LT(this->distance(this->state.pose, held), inhand_test::Tol<S>::kExact) << what;
    EXPECT_LT(this->angle(this->state.pose, held), inhand_test::Tol<S>::kExact / 0.05) << what;
    EXPECT_TRUE(this->finite()) << what;
  };
  // The history covers the last kHistory cycles; the still object keeps `held` exact.
  expectUnchanged(this->frame(k, this->past[std::size_t(k - this->kHistory - 2)], k - this->kHistory - 2),
                  kFlagPoseFrameStale, "older than the history");
  ++k;
  P nan = this->truth;
  nan.translation.x() = std::numeric_limits<S>::quiet_NaN();
  expectUnchanged(this->frame(k, nan, k - 2), kFlagPoseFrameRejected, "NaN");
  ++k;
  P scaled = this->truth;
  scaled.rotation *= S(1.1);
  expectUnchanged(this->frame(k, scaled, k - 2), kFlagPoseFrameRejected, "not a rotation");
  ++k;
  expectUnchanged(this->frame(k, this->truth, k + 3), kFlagPoseFrameRejected, "future stamp");
  ++k;
  expectUnchanged(this->cycle(k, this->truth, std::numeric_limits<S>::infinity(), true), kFlagPoseFrameRejected,
                  "infinite stamp");
  ++k;
  P far = this->truth;
  far.translation.y() += S(0.05);
  expectUnchanged(this->frame(k, far, k - 1), kFlagPoseFrameRejected, "outlier");
  ++k;
  P turned = this->truth;
  turned.rotation = inhand::expSO3<S>(inhand::Vector3<S>(S(0.5), S(0), S(0))) * turned.rotation;
  expectUnchanged(this->frame(k, turned, k - 1), kFlagPoseFrameRejected, "rotation outlier");
  ++k;
  // After an exact pose, a frame stamped before it is stale.
  EXPECT_EQ(this->exact(k), 0u);
  ++k;
  expectUnchanged(this->frame(k, this->truth, k - 2), kFlagPoseFrameStale, "older than the exact pose");
  ++k;
  // outliers_to_reset in a row (the exact pose restarted the count): the next valid frame replaces the estimate.
  this->options.outliers_to_reset = 3;
  expectUnchanged(this->frame(k, far, k - 1), kFlagPoseFrameRejected, "outlier 1");
  ++k;
  expectUnchanged(this->frame(k, far, k - 1), kFlagPoseFrameRejected, "outlier 2");
  ++k;
  expectUnchanged(this->frame(k, far, k - 1), kFlagPoseFrameRejected, "outlier 3");
  ++k;
  EXPECT_EQ(this->frame(k, far, k - 1), 0u);
  EXPECT_LT(this->distance(this->state.pose, far), 1e-6);
}

// No finite output is lost to degenerate contacts: coincident points (the
// translation still follows), zero or one contact (the estimate holds), a
// NaN contact point (ignored) and a NaN time.
TYPED_TEST(ObjectEstimation, DegenerateContactsGiveNoNaN) {
  using S = TypeParam;
  EXPECT_EQ(this->exact(0), 0u);
  for (auto& p : this->local) p = inhand::Vector3<S>(S(0.01), S(0.02), S(0));
  this->state.reset();
  EXPECT_EQ(this->exact(0), 0u);
  const inhand::Vector3<S> start = this->pose_out.translation;
  this->truth.translation += inhand::Vector3<S>(S(0.001), S(0), S(0));
  EXPECT_EQ(this->none(1), 0u);
  EXPECT_TRUE(this->finite());
  EXPECT_TRUE(inhand::isRotation<S>(this->pose_out.rotation));
  EXPECT_NEAR(double(this->pose_out.translation.x() - start.x()), 0.001, 1e-6);
  for (const int n : {0, 1}) {
    this->contacts = n;
    const auto held = this->state.pose;
    this->move(10);
    EXPECT_EQ(this->none(2 + n), 0u);
    EXPECT_TRUE(this->finite());
    EXPECT_EQ(this->distance(this->pose_out, held), 0.0) << n;
  }
  this->contacts = 5;
  EXPECT_EQ(this->none(4), 0u);
  this->place();
  this->data.finger[2].contact_point.x() = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(inhand::updateObjectEstimate(this->options, this->data, S(0.005), this->truth, S(0.004), true, this->state,
                                         this->pose_out),
            0u);
  EXPECT_TRUE(this->finite());
  EXPECT_EQ(inhand::updateObjectEstimate(this->options, this->data, std::numeric_limits<S>::quiet_NaN(), this->truth,
                                         S(0.004), true, this->state, this->pose_out),
            kFlagPoseFrameRejected);
  EXPECT_TRUE(this->finite());
}

// The Jacobi eigen-decomposition: A V = V diag(lambda), V orthonormal.
TYPED_TEST(ObjectEstimation, SymmetricEigen4Decomposes) {
  using S = TypeParam;
  Eigen::Matrix<S, 4, 4> a;
  a << 4, 1, -2, 0.5, 1, 3, 0.25, 1, -2, 0.25, -1, 2, 0.5, 1, 2, 0;
  Eigen::Matrix<S, 4, 4> d = a, v;
  inhand::detail::symmetricEigen4<S>(d, v);
  const Eigen::Matrix<S, 4, 4> back = v * d.diagonal().asDiagonal() * v.transpose();
  EXPECT_LT(double((back - a).cwiseAbs().maxCoeff()), 20 * inhand_test::Tol<S>::kExact);
  EXPECT_LT(double((v.transpose() * v - Eigen::Matrix<S, 4, 4>::Identity()).cwiseAbs().maxCoeff()),
            20 * inhand_test::Tol<S>::kExact);
}

}  // namespace
