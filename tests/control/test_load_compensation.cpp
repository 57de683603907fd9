// Load compensation: a PI law on the position error, bounded with its
// integral, holding without feedback, zero when off or misconfigured.
#include <gtest/gtest.h>

#include <limits>

#include "test_support.hpp"

namespace {

template <typename S>
class LoadCompensation : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(LoadCompensation, Scalars);

TYPED_TEST(LoadCompensation, OffOrMisconfiguredGivesZeroAndClearsTheIntegral) {
  using S = TypeParam;
  inhand::LoadCompensationOptions<S> lc;
  inhand::LoadCompensationState<S> st;
  st.integral = inhand::Vector3<S>(1, 2, 3);
  EXPECT_EQ(inhand::updateLoadCompensation(lc, true, inhand::Vector3<S>(S(0.01), 0, 0), S(0.001), st),
            inhand::Vector3<S>::Zero());
  EXPECT_EQ(st.integral, inhand::Vector3<S>::Zero());
  lc.enabled = true;
  lc.stiffness = S(-1);
  st.integral = inhand::Vector3<S>(1, 2, 3);
  EXPECT_EQ(inhand::updateLoadCompensation(lc, true, inhand::Vector3<S>(S(0.01), 0, 0), S(0.001), st),
            inhand::Vector3<S>::Zero());
  EXPECT_EQ(st.integral, inhand::Vector3<S>::Zero());
}

TYPED_TEST(LoadCompensation, PiLawOnThePositionError) {
  using S = TypeParam;
  inhand::LoadCompensationOptions<S> lc;
  lc.enabled = true;
  inhand::LoadCompensationState<S> st;
  const inhand::Vector3<S> e(S(0.001), S(-0.002), 0);
  const S dt(0.001);
  const inhand::Vector3<S> r = inhand::updateLoadCompensation(lc, true, e, dt, st);
  const Eigen::Vector3d ed = e.template cast<double>();
  EXPECT_LT((st.integral.template cast<double>() - 1000 * 0.001 * ed).norm(), 1e-7);
  EXPECT_LT((r.template cast<double>() - (100 * ed + 1000 * 0.001 * ed)).norm(), 1e-6);
  // No feedback (or a NaN error): the integral holds and is the resultant.
  const inhand::Vector3<S> held = st.integral;
  EXPECT_EQ(inhand::updateLoadCompensation(lc, false, e, dt, st), held);
  const inhand::Vector3<S> nan = inhand::Vector3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
  EXPECT_EQ(inhand::updateLoadCompensation(lc, true, nan, dt, st), held);
  EXPECT_EQ(st.integral, held);
  st.reset();
  EXPECT_EQ(st.integral, inhand::Vector3<S>::Zero());
}

TYPED_TEST(LoadCompensation, ResultantAndIntegralAreBounded) {
  using S = TypeParam;
  inhand::LoadCompensationOptions<S> lc;
  lc.enabled = true;
  inhand::LoadCompensationState<S> st;
  const inhand::Vector3<S> e(S(0.1), 0, 0);  // 10 N of P alone
  for (int k = 0; k < 1000; ++k) {
    const inhand::Vector3<S> r = inhand::updateLoadCompensation(lc, true, e, S(0.01), st);
    ASSERT_LE(double(r.norm()), 5 * (1 + 1e-6));
    ASSERT_LE(double(st.integral.norm()), 5 * (1 + 1e-6));
  }
  EXPECT_NEAR(double(st.integral.norm()), 5, 1e-5);  // no wind-up past the bound
}

}  // namespace
