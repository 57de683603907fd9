// The sensor model: Gaussian noise statistics, dropouts and the tactile array.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "inhand_sim/sensors.hpp"
#include "test_support.hpp"

namespace {

using namespace inhand_test;

struct Truth {
  std::vector<inhand_sim::ContactReading> readings;
  std::vector<inhand::Pose<double>> distal;
};

Truth oneContact(const inhand::ShadowHandModel<double>& model, const Eigen::Vector3d& local) {
  Truth t;
  t.readings.resize(5);
  t.distal.resize(5);
  inhand::HandData<double, 5, 5> data(model);
  EXPECT_EQ(inhand::forwardKinematics(model, data, model.neutralConfiguration()), inhand::Status::kOk);
  for (int f = 0; f < 5; ++f) t.distal[std::size_t(f)] = data.finger[std::size_t(f)].link.back();
  auto& r = t.readings[0];
  r.in_contact = true;
  r.point_local = local;
  r.point = t.distal[0].act(local);
  r.normal = t.distal[0].rotation * (local - model.fingers[0].fingertip.center).normalized();
  r.normal_force = 1.0;
  return t;
}

TEST(SensorModel, ExactByDefault) {
  const auto model = inhand::shadowHand<double>();
  const auto& tip = model.fingers[0].fingertip;
  const Truth t = oneContact(model, tip.center - tip.radius * Eigen::Vector3d::UnitY());
  inhand_sim::SensorModel sensors(model, inhand_sim::NoiseOptions{});
  const auto m = sensors.measure(t.readings, t.distal);
  ASSERT_TRUE(m[0].valid);
  EXPECT_EQ(m[0].point, t.readings[0].point);
  EXPECT_EQ(m[0].normal, t.readings[0].normal);
  EXPECT_EQ(m[0].force, 1.0);
  for (int f = 1; f < 5; ++f) EXPECT_FALSE(m[std::size_t(f)].valid);
}

TEST(SensorModel, GaussianNoiseHasTheConfiguredMeanAndSigma) {
  const auto model = inhand::shadowHand<double>();
  const auto& tip = model.fingers[0].fingertip;
  const Truth t = oneContact(model, tip.center - tip.radius * Eigen::Vector3d::UnitY());
  inhand_sim::SensorModel sensors(model, inhand_sim::NoiseOptions::paper());
  const int n = 40000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  double fs = 0, fs2 = 0;
  for (int k = 0; k < n; ++k) {
    const auto m = sensors.measure(t.readings, t.distal);
    const Eigen::Vector3d e = m[0].point - t.readings[0].point;
    sum += e;
    sum2 += e.cwiseProduct(e);
    fs += m[0].force - 1.0;
    fs2 += (m[0].force - 1.0) * (m[0].force - 1.0);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d sigma = (sum2 / n - mean.cwiseProduct(mean)).cwiseSqrt();
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(mean[i]), 4 * 0.005 / std::sqrt(double(n)));
    EXPECT_NEAR(sigma[i], 0.005, 0.005 * 0.03);
  }
  EXPECT_LT(std::abs(fs / n), 4 * 0.3 / std::sqrt(double(n)));
  EXPECT_NEAR(std::sqrt(fs2 / n - (fs / n) * (fs / n)), 0.3, 0.3 * 0.03);
  // Seeded: the same seed gives the same sequence.
  inhand_sim::SensorModel a(model, inhand_sim::NoiseOptions::paper()), b(model, inhand_sim::NoiseOptions::paper());
  EXPECT_EQ(a.measure(t.readings, t.distal)[0].point, b.measure(t.readings, t.distal)[0].point);
}

TEST(SensorModel, DropoutsHideContactsForKCycles) {
  const auto model = inhand::shadowHand<double>();
  const auto& tip = model.fingers[0].fingertip;
  const Truth t = oneContact(model, tip.center - tip.radius * Eigen::Vector3d::UnitY());
  inhand_sim::NoiseOptions p;
  p.dropout_probability = 0.01;
  p.dropout_cycles = 5;
  inhand_sim::SensorModel sensors(model, p);
  int lost = 0, runs = 0, run = 0;
  const int n = 50000;
  for (int k = 0; k < n; ++k) {
    const bool valid = sensors.measure(t.readings, t.distal)[0].valid;
    if (!valid) {
      ++lost;
      ++run;
    } else if (run > 0) {
      EXPECT_EQ(run % 5, 0) << "dropouts last k cycles (back-to-back ones add up)";
      ++runs;
      run = 0;
    }
  }
  const double expected = 5 * 0.01 / (1 + 4 * 0.01);  // fraction of cycles inside a dropout
  EXPECT_NEAR(double(lost) / n, expected, 0.008);
  EXPECT_GT(runs, 100);
}

TEST(SensorModel, TactileArrayQuantisesToTaxelsOnThePad) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::NoiseOptions p;
  p.tactile_array = true;
  inhand_sim::SensorModel sensors(model, p);
  EXPECT_EQ(sensors.taxels(0).size(), 34u);
  const double pitch = sensors.taxelPitch(0);
  EXPECT_GT(pitch, 2.0e-3);
  EXPECT_LT(pitch, 4.0e-3);
  const auto& tip = model.fingers[0].fingertip;
  std::mt19937 rng(4);
  std::set<std::tuple<long, long, long>> distinct;
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    // True contact points spread over the pad (within 50 deg of its centre).
    Eigen::Vector3d d;
    do {
      d = randomUnitVector(rng);
    } while (d.dot(Eigen::Vector3d(0, -std::cos(0.35), std::sin(0.35))) < std::cos(0.87));
    const Truth t = oneContact(model, tip.center + tip.radius * d);
    const auto m = sensors.measure(t.readings, t.distal);
    ASSERT_TRUE(m[0].valid);
    const Eigen::Vector3d local = t.distal[0].actInverse(m[0].point);
    EXPECT_NEAR((local - tip.center).norm(), tip.radius, 1e-12) << "on the pad surface";
    EXPECT_NEAR(m[0].normal.norm(), 1.0, 1e-12);
    worst = std::max(worst, (m[0].point - t.readings[0].point).norm());
    distinct.insert({std::lround(local.x() * 1e6), std::lround(local.y() * 1e6), std::lround(local.z() * 1e6)});
  }
  EXPECT_LT(worst, pitch) << "quantisation error below one pitch";
  EXPECT_GT(worst, 0.1e-3) << "but really quantised";
  EXPECT_LT(distinct.size(), 2000u);
}

}  // namespace
