// The force planner on the hand's contacts: scaled desired forces, the load's
// resultant, force targets of the active fingers only.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace {

template <typename S>
class GraspForces : public ::testing::Test {
 protected:
  inhand::ShadowHandModel<S> model = inhand::shadowHand<S>();
  inhand::ControllerOptions<S, 5, 5> config{model};
  inhand::HandData<S, 5, 5> data{model};
  inhand::ForcePlanInput<S, 5> plan;
  inhand::ForcePlanResult<S, 5> plan_out;
  inhand::ControllerOutput<S, 5, 5> out{model};

  GraspForces() {
    config.planner.type = inhand::ForcePlannerType::kOpposing;  // the paper's planner, exact on opposed normals
    // First finger and thumb opposed along x (the thumb is the opposing finger).
    for (std::size_t f : {std::size_t(0), std::size_t(4)}) {
      out.finger[f].active = true;
      data.finger[f].contact_normal = inhand::Vector3<S>(f == 0 ? S(1) : S(-1), S(0), S(0));
      data.finger[f].contact_point = inhand::Vector3<S>(f == 0 ? S(-0.02) : S(0.02), S(0), S(0));
    }
  }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(GraspForces, Scalars);

TYPED_TEST(GraspForces, ScaledDesiredForcesAndZeroResultant) {
  using S = TypeParam;
  this->out.grip_scale = S(2);
  EXPECT_EQ(inhand::planGraspForces(this->config, this->data, inhand::Vector3<S>::Zero().eval(), this->plan,
                                    this->plan_out, this->out),
            0u);
  EXPECT_NEAR(double(this->out.finger[0].force_target), 2.0, 1e-6);
  EXPECT_NEAR(double(this->out.finger[4].force_target), 2.0, 1e-6);
  EXPECT_EQ(this->out.finger[1].force_target, S(0));
  EXPECT_LT(double(this->out.residual_force.norm()), 1e-6);
}

TYPED_TEST(GraspForces, TheLoadIsCarriedByTheOpposingFinger) {
  using S = TypeParam;
  this->config.planner.min_force_ratio = S(0);  // the thumb may grip less than asked
  this->out.load_force = inhand::Vector3<S>(S(0.5), S(0), S(0));
  EXPECT_EQ(inhand::planGraspForces(this->config, this->data, inhand::Vector3<S>::Zero().eval(), this->plan,
                                    this->plan_out, this->out),
            0u);
  EXPECT_NEAR(double(this->out.finger[0].force_target), 1.0, 1e-6);
  EXPECT_NEAR(double(this->out.finger[4].force_target), 0.5, 1e-6);  // 1 N against, 0.5 N of load along +x
  EXPECT_LT(double(this->out.residual_force.norm()), 1e-6);
}

TYPED_TEST(GraspForces, APlannerRejectionIsFlagged) {
  using S = TypeParam;
  this->out.finger[4].active = false;  // the opposing finger without contact
  this->out.finger[1].active = true;
  this->data.finger[1].contact_normal = inhand::Vector3<S>(S(-1), S(0), S(0));
  EXPECT_EQ(inhand::planGraspForces(this->config, this->data, inhand::Vector3<S>::Zero().eval(), this->plan,
                                    this->plan_out, this->out),
            std::uint32_t(inhand::kFlagForcePlanner));
  EXPECT_NEAR(double(this->out.finger[0].force_target), 1.0, 1e-6);  // the desired forces
}

}  // namespace
