// The camera model: frame rate, latency, noise statistics, occlusion gaps and
// seeding. Statistical tolerances are 5 standard errors of the estimate for
// the sample drawn (a correct model fails one such check with probability
// below 1e-6; the seeds are fixed, so the outcome is reproducible).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "inhand/core/so3.hpp"
#include "inhand_sim/camera.hpp"

namespace {

using inhand_sim::CameraFrame;
using inhand_sim::CameraModel;
using inhand_sim::CameraOptions;

/// A moving object: the true pose at time t, so that a frame can be checked
/// against the pose at its capture time, not at its delivery.
inhand::Pose<double> truth(double t) {
  inhand::Pose<double> p;
  p.translation = Eigen::Vector3d(0.01 * std::sin(2 * t), 0.02 * std::cos(t), 0.1 + 0.005 * t);
  p.rotation = inhand::expSO3<double>(Eigen::Vector3d(0.2 * std::sin(t), -0.1, 0.5 * std::cos(0.5 * t)));
  return p;
}

/// Polls @p camera every @p period from 0 for @p cycles cycles; the frames
/// delivered and the times they were delivered at.
struct Polled {
  std::vector<CameraFrame> frames;
  std::vector<double> delivered_at;
  std::vector<char> occluded;  ///< Per poll.
};
Polled pollEvery(CameraModel& camera, double period, long cycles) {
  Polled r;
  r.occluded.reserve(std::size_t(cycles));
  for (long k = 0; k < cycles; ++k) {
    const double t = double(k) * period;
    const auto frame = camera.poll(t, truth(t));
    r.occluded.push_back(camera.occluded() ? 1 : 0);
    if (!frame) continue;
    r.frames.push_back(*frame);
    r.delivered_at.push_back(t);
  }
  return r;
}

CameraOptions exact() {
  CameraOptions o = CameraOptions::defaults();
  o.position_sigma = o.rotation_sigma = 0;
  return o;
}

TEST(CameraModel, OffByDefaultAndThenNoFrames) {
  const CameraOptions off;
  EXPECT_FALSE(off.enabled);
  CameraModel camera(off);
  const Polled r = pollEvery(camera, 1e-3, 5000);
  EXPECT_TRUE(r.frames.empty());
  EXPECT_EQ(camera.captured(), 0);
  // The defaults when on.
  const CameraOptions on = CameraOptions::defaults();
  EXPECT_TRUE(on.enabled);
  EXPECT_EQ(on.rate, 30.0);
  EXPECT_EQ(on.latency, 0.05);
  EXPECT_EQ(on.position_sigma, 0.001);
  EXPECT_EQ(on.rotation_sigma, 0.02);
  EXPECT_EQ(on.occlusion_rate, 0.0);
}

// Frame i is captured at the first poll at or after i / rate and delivered at
// the first poll at or after its capture + latency: both within one period.
TEST(CameraModel, FrameRateAndLatencyAreExactToOneControlCycle) {
  struct Case {
    double rate, latency, period;
  };
  for (const Case& c : {Case{30, 0.05, 1e-3}, Case{60, 0.0505, 1e-3}, Case{25, 0, 4e-3}, Case{7, 0.3, 2e-3}}) {
    SCOPED_TRACE(::testing::Message() << c.rate << " Hz, " << c.latency << " s, period " << c.period);
    CameraOptions o = exact();
    o.rate = c.rate;
    o.latency = c.latency;
    CameraModel camera(o);
    const double duration = 10;
    const long cycles = std::lround(duration / c.period);
    const Polled r = pollEvery(camera, c.period, cycles);
    const double last = double(cycles - 1) * c.period;
    // Every capture instant up to last - latency has been delivered.
    const long expected = long(std::floor((last - c.latency) * c.rate)) + 1;
    EXPECT_NEAR(double(r.frames.size()), double(expected), 1.0);
    EXPECT_EQ(camera.superseded(), 0);
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
      const double instant = double(i) / c.rate;
      const double stamp = r.frames[i].stamp;
      EXPECT_GE(stamp, instant - 1e-9) << i;
      EXPECT_LT(stamp, instant + c.period - 1e-9) << i;
      const double age = r.delivered_at[i] - stamp;
      EXPECT_GE(age, c.latency - 1e-9) << i;
      EXPECT_LT(age, c.latency + c.period - 1e-9) << i;
      // Without noise the frame is the true pose at its capture time.
      const auto p = truth(stamp);
      EXPECT_EQ(r.frames[i].pose.translation, p.translation) << i;
      EXPECT_EQ(r.frames[i].pose.rotation, p.rotation) << i;
    }
  }
  // Polled from 13 ms on: the first capture is at the first instant after
  // that, 1/30 s, and the others follow at the rate.
  {
    CameraModel late(exact());
    std::vector<double> stamps;
    for (long k = 13; k < 1000; ++k) {
      const double t = double(k) * 1e-3;
      if (const auto frame = late.poll(t, truth(t))) stamps.push_back(frame->stamp);
    }
    ASSERT_GT(stamps.size(), 20u);
    for (std::size_t i = 0; i < stamps.size(); ++i) {
      EXPECT_GE(stamps[i], double(i + 1) / 30 - 1e-9) << i;
      EXPECT_LT(stamps[i], double(i + 1) / 30 + 1e-3 - 1e-9) << i;
    }
  }
  // A rate above the polling rate captures at every poll, one frame each.
  CameraOptions fast = exact();
  fast.rate = 2000;
  CameraModel camera(fast);
  const Polled r = pollEvery(camera, 1e-3, 1000);
  EXPECT_EQ(camera.captured(), 1000);
  EXPECT_EQ(long(r.frames.size()), 1000 - 50);  // the last 50 ms still in flight
  for (std::size_t i = 0; i < r.frames.size(); ++i) EXPECT_NEAR(r.frames[i].stamp, double(i) * 1e-3, 1e-12);
}

// Position noise per axis and rotation-vector noise per component of
// log(R_frame R_true^T): mean 0 and the configured sigma. With n samples the
// mean's standard error is sigma / sqrt(n), the sample sigma's sigma / sqrt(2 n).
TEST(CameraModel, NoiseHasZeroMeanAndTheConfiguredSigma) {
  const CameraOptions o = CameraOptions::defaults();
  CameraModel camera(o);
  const Polled r = pollEvery(camera, 1e-3, 400000);  // 400 s at 30 Hz
  const double n = double(r.frames.size());
  ASSERT_GT(n, 11900);
  Eigen::Vector3d sp = Eigen::Vector3d::Zero(), sp2 = sp, sr = sp, sr2 = sp;
  for (const CameraFrame& f : r.frames) {
    const auto p = truth(f.stamp);
    const Eigen::Vector3d ep = f.pose.translation - p.translation;
    const Eigen::Vector3d er = inhand::logSO3<double>(f.pose.rotation * p.rotation.transpose());
    sp += ep;
    sp2 += ep.cwiseProduct(ep);
    sr += er;
    sr2 += er.cwiseProduct(er);
  }
  for (int i = 0; i < 3; ++i) {
    const double mp = sp[i] / n, mr = sr[i] / n;
    EXPECT_LT(std::abs(mp), 5 * o.position_sigma / std::sqrt(n)) << i;
    EXPECT_LT(std::abs(mr), 5 * o.rotation_sigma / std::sqrt(n)) << i;
    EXPECT_NEAR(std::sqrt(sp2[i] / n - mp * mp), o.position_sigma, 5 * o.position_sigma / std::sqrt(2 * n)) << i;
    EXPECT_NEAR(std::sqrt(sr2[i] / n - mr * mr), o.rotation_sigma, 5 * o.rotation_sigma / std::sqrt(2 * n)) << i;
  }
}

// Gaps at 1 per second of visibility, each U(0.1, 0.5) s long: a renewal
// process of cycles C = V + G (visible time V, gap G). Over T seconds there are
// N = T / E[C] cycles; the occluded fraction f = E[G] / E[C] has the standard
// error sqrt(Var(G - f C) / N) / E[C], the mean gap sqrt(Var(G) / N).
TEST(CameraModel, OcclusionGapsHaveTheConfiguredRateAndLengths) {
  CameraOptions o = exact();
  o.occlusion_rate = 1.0;
  CameraModel camera(o);
  const double dt = 1e-3, duration = 3000;
  const Polled r = pollEvery(camera, dt, std::lround(duration / dt));
  // Gap runs of polls: a gap of length G covers ceil(G / dt) polls.
  std::vector<double> gaps;
  long occluded = 0, length = 0;
  for (char c : r.occluded) {
    occluded += c;
    if (c) {
      ++length;
    } else if (length > 0) {
      gaps.push_back(double(length) * dt);
      length = 0;
    }
  }
  ASSERT_GT(gaps.size(), 1000u);
  double sum = 0, shortest = 1, longest = 0;
  for (double g : gaps) {
    EXPECT_GE(g, o.occlusion_min - 1e-9);
    EXPECT_LE(g, o.occlusion_max + dt + 1e-9);
    sum += g;
    shortest = std::min(shortest, g);
    longest = std::max(longest, g);
  }
  EXPECT_LT(shortest, 0.11) << "the lengths fill [0.1, 0.5]";
  EXPECT_GT(longest, 0.49);
  // Moments on the poll grid: V is 1 / p polls on average with p = 1 - exp(-dt)
  // the chance per poll (Var V = (1 - p) / p^2 polls^2), G is ceil(U / dt) polls.
  const double p = 1 - std::exp(-o.occlusion_rate * dt);
  const double ev = dt / p, var_v = dt * dt * (1 - p) / (p * p);
  const double eg = 0.3 + dt / 2, var_g = 0.4 * 0.4 / 12;
  const double ec = ev + eg, f = eg / ec;
  const double cycles = duration / ec;
  const double se_f = std::sqrt(((1 - f) * (1 - f) * var_g + f * f * var_v) / cycles) / ec;
  EXPECT_NEAR(double(occluded) / double(r.occluded.size()), f, 5 * se_f);
  EXPECT_NEAR(sum / double(gaps.size()), eg, 5 * std::sqrt(var_g / cycles));
  // No frame is captured during a gap: each frame's capture poll was visible,
  // and the share 1 - f of the capture instants gave a frame (a gap of length
  // G hides G * rate instants on average, within one: a variance of at most
  // 1 per gap added to the count).
  for (const CameraFrame& frame : r.frames) EXPECT_FALSE(r.occluded[std::size_t(std::lround(frame.stamp / dt))]);
  const double instants = duration * o.rate;
  const double se_captured = std::sqrt(se_f * se_f + double(gaps.size()) / (instants * instants));
  EXPECT_NEAR(double(camera.captured()) / instants, 1 - f, 5 * se_captured);
}

TEST(CameraModel, DeterministicForASeedAndDifferentAcrossSeeds) {
  CameraOptions o = CameraOptions::defaults();
  o.occlusion_rate = 2;
  CameraModel a(o), b(o);
  const Polled ra = pollEvery(a, 1e-3, 20000), rb = pollEvery(b, 1e-3, 20000);
  ASSERT_EQ(ra.frames.size(), rb.frames.size());
  for (std::size_t i = 0; i < ra.frames.size(); ++i) {
    EXPECT_EQ(ra.frames[i].stamp, rb.frames[i].stamp);
    EXPECT_EQ(ra.frames[i].pose.translation, rb.frames[i].pose.translation);
    EXPECT_EQ(ra.frames[i].pose.rotation, rb.frames[i].pose.rotation);
  }
  EXPECT_EQ(ra.occluded, rb.occluded);
  o.seed = 2;
  CameraModel c(o);
  const Polled rc = pollEvery(c, 1e-3, 20000);
  EXPECT_NE(ra.occluded, rc.occluded) << "another occlusion pattern";
  ASSERT_FALSE(rc.frames.empty());
  EXPECT_NE(ra.frames[0].pose.translation, rc.frames[0].pose.translation) << "other noise";
}

}  // namespace
