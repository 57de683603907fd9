// Rigid-motion rejection: a common translation or rotation of the force
// parts is removed, a squeeze stays; nothing happens for share 0 or fewer
// than two contacts.
#include <gtest/gtest.h>

#include <limits>

#include "test_support.hpp"

namespace {

template <typename S>
class RigidMotionRejection : public ::testing::Test {
 protected:
  inhand::ShadowHandModel<S> model = inhand::shadowHand<S>();
  inhand::HandData<S, 5, 5> data{model};
  inhand::FixedOrDynamicArray<inhand::FingerOutput<S>, 5> finger{};
  const inhand::Vector3<S> center{S(0), S(0), S(0.1)};

  /// Three contacts around the center, force parts @p u(c - center).
  template <typename F>
  void setUp(F u) {
    const inhand::Vector3<S> offsets[] = {
        {S(0.03), S(0), S(0)}, {S(-0.015), S(0.026), S(0)}, {S(-0.015), S(-0.026), S(0)}};
    for (std::size_t f = 0; f < 5; ++f) {
      finger[f] = inhand::FingerOutput<S>();
      finger[f].active = f < 3;
      data.finger[f].contact_point = center + (f < 3 ? offsets[f] : inhand::Vector3<S>::Zero());
      const inhand::Vector3<S> r = data.finger[f].contact_point - center;
      finger[f].velocity.position_part = inhand::Vector3<S>(S(0.001), S(0), S(0));
      finger[f].velocity.force_part = u(r);
      finger[f].velocity.total = finger[f].velocity.position_part + finger[f].velocity.force_part;
    }
  }
  double maxForcePart() const {
    double m = 0;
    for (std::size_t f = 0; f < 3; ++f) m = std::max(m, double(finger[f].velocity.force_part.norm()));
    return m;
  }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(RigidMotionRejection, Scalars);

TYPED_TEST(RigidMotionRejection, RemovesACommonTwist) {
  using S = TypeParam;
  const inhand::Vector3<S> v(S(0.01), S(-0.02), S(0.005)), w(S(0.1), S(0.2), S(-0.3));
  this->setUp([&](const inhand::Vector3<S>& r) { return inhand::Vector3<S>(v + w.cross(r)); });
  inhand::rejectRigidForceMotion(S(1), this->data, this->center, this->finger);
  EXPECT_LT(this->maxForcePart(), (std::is_same<S, float>::value ? 1e-5 : 1e-9));
  for (std::size_t f = 0; f < 3; ++f) {
    const auto& vel = this->finger[f].velocity;
    EXPECT_EQ(vel.total, inhand::Vector3<S>(vel.position_part + vel.force_part));
  }
  // Half of it with share 0.5.
  this->setUp([&](const inhand::Vector3<S>&) { return inhand::Vector3<S>(v); });
  inhand::rejectRigidForceMotion(S(0.5), this->data, this->center, this->finger);
  EXPECT_NEAR(double((this->finger[0].velocity.force_part - v / S(2)).norm()), 0.0, 1e-6);
}

TYPED_TEST(RigidMotionRejection, KeepsASqueeze) {
  using S = TypeParam;
  // Each contact pushed toward the center in the plane: no net twist.
  this->setUp([&](const inhand::Vector3<S>& r) {
    inhand::Vector3<S> in = -r;
    in.z() = S(0);
    return inhand::Vector3<S>(in.normalized() * S(0.01));
  });
  const auto before = this->finger;
  inhand::rejectRigidForceMotion(S(1), this->data, this->center, this->finger);
  for (std::size_t f = 0; f < 3; ++f)
    EXPECT_LT(double((this->finger[f].velocity.force_part - before[f].velocity.force_part).norm()), 2e-3);
}

TYPED_TEST(RigidMotionRejection, NothingForShareZeroNaNOrOneContact) {
  using S = TypeParam;
  const inhand::Vector3<S> v(S(0.01), S(0), S(0));
  this->setUp([&](const inhand::Vector3<S>&) { return v; });
  for (const S share : {S(0), S(-1), std::numeric_limits<S>::quiet_NaN()}) {
    inhand::rejectRigidForceMotion(share, this->data, this->center, this->finger);
    EXPECT_EQ(this->finger[0].velocity.force_part, v);
  }
  this->finger[1].active = this->finger[2].active = false;
  inhand::rejectRigidForceMotion(S(1), this->data, this->center, this->finger);
  EXPECT_EQ(this->finger[0].velocity.force_part, v);
}

}  // namespace
