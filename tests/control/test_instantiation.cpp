// Explicit instantiation of the controller and of every stage for each
// supported scalar and sizing: every member compiles, not only those the
// other tests call. Also: a controller cannot be built from a temporary model.
#include <gtest/gtest.h>

#include <type_traits>

#include "test_support.hpp"

namespace inhand {

#define INHAND_INSTANTIATE_STAGES(S, F, J)                                                                             \
  template struct ControllerOptions<S, F, J>;                                                                          \
  template struct ControllerInput<S, F, J>;                                                                            \
  template struct ControllerOutput<S, F, J>;                                                                           \
  template struct SlipState<S, F>;                                                                                     \
  template std::uint32_t validateTiming<S, F, J>(const ControllerOptions<S, F, J>&, const S&, const S&,                \
                                                 MeasurementClock<S>&, S&);                                            \
  template std::uint32_t validateContact<S, F, J>(const ContactMeasurement<S>&, const Vector3<S>&,                     \
                                                  const ControllerOptions<S, F, J>&, bool&, Vector3<S>&, S&);          \
  template std::uint32_t updateContacts<S, F, J>(                                                                      \
      const HandModel<S, F, J>&, HandData<S, F, J>&, const FixedOrDynamicArray<ContactMeasurement<S>, F>&,             \
      const ControllerOptions<S, F, J>&, FixedOrDynamicArray<FingerOutput<S>, F>&);                                    \
  template std::uint32_t validateObjectPose<S, F, J>(const Pose<S>&, const HandData<S, F, J>&, const S&, Vector3<S>&); \
  template std::uint32_t validateJoints<S>(const Eigen::MatrixBase<typename HandModel<S, F, J>::JointVector>&,         \
                                           const typename HandModel<S, F, J>::JointVector&,                            \
                                           const typename HandModel<S, F, J>::JointVector&, const S&,                  \
                                           typename HandModel<S, F, J>::JointVector&);                                 \
  template std::uint32_t limitCommand<S>(                                                                              \
      const typename HandModel<S, F, J>::JointVector&, const typename HandModel<S, F, J>::JointVector&,                \
      const typename HandModel<S, F, J>::JointVector&, const typename HandModel<S, F, J>::JointVector&,                \
      const typename HandModel<S, F, J>::JointVector&, const typename HandModel<S, F, J>::JointVector&, const S&,      \
      typename HandModel<S, F, J>::JointVector&, typename HandModel<S, F, J>::JointVector&);                           \
  template bool updateSlip<S, F, J>(const GripAdaptationOptions<S>&, const HandData<S, F, J>&, const S&,               \
                                    const Pose<S>&, bool, SlipState<S, F>&);                                           \
  template void rejectRigidForceMotion<S, F, J>(S, const HandData<S, F, J>&, const Vector3<S>&,                        \
                                                FixedOrDynamicArray<FingerOutput<S>, F>&);                             \
  INHAND_INSTANTIATE_ESTIMATION(S, F, J)

#define INHAND_INSTANTIATE_ESTIMATION(S, F, J)                                                                   \
  template struct ObjectEstimateState<S, F>;                                                                     \
  template bool contactMotion<S, F, J>(const ObjectEstimationOptions<S>&, const HandData<S, F, J>&,              \
                                       const FixedOrDynamicArray<EstimatorContact<S>, F>&, Pose<S>&);            \
  template Pose<S> motionSince<S, F, 128>(const ObjectEstimateState<S, F>&, const S&);                           \
  template std::uint32_t fuseObjectFrame<S, F, 128>(const ObjectEstimationOptions<S>&, const Pose<S>&, const S&, \
                                                    const S&, ObjectEstimateState<S, F>&);                       \
  template std::uint32_t updateObjectEstimate<S, F, J, 128>(const ObjectEstimationOptions<S>&,                   \
                                                            const HandData<S, F, J>&, const S&, const Pose<S>&,  \
                                                            const S&, bool, ObjectEstimateState<S, F>&, Pose<S>&);

#define INHAND_INSTANTIATE_SCALAR_STAGES(S)                                                                           \
  template struct GripAdaptationOptions<S>;                                                                           \
  template struct GripAdaptationState<S>;                                                                             \
  template struct LoadCompensationOptions<S>;                                                                         \
  template struct LoadCompensationState<S>;                                                                           \
  template struct MeasurementClock<S>;                                                                                \
  template struct ContactMeasurement<S>;                                                                              \
  template struct FingerOutput<S>;                                                                                    \
  template struct ContactSlip<S>;                                                                                     \
  template struct ObjectEstimationOptions<S>;                                                                         \
  template struct ObjectMotionSample<S>;                                                                              \
  template struct EstimatorContact<S>;                                                                                \
  template void detail::symmetricEigen4<S>(Eigen::Matrix<S, 4, 4>&, Eigen::Matrix<S, 4, 4>&);                         \
  template S gripCeiling<S>(const GripAdaptationOptions<S>&, const S&);                                               \
  template S gripStartScale<S>(const GripAdaptationOptions<S>&, const S&);                                            \
  template void resetGripAdaptation<S>(const GripAdaptationOptions<S>&, GripAdaptationState<S>&, const S&);           \
  template S gripScale<S>(const GripAdaptationOptions<S>&, const GripAdaptationState<S>&);                            \
  template bool updateGripAdaptation<S>(const GripAdaptationOptions<S>&, bool, bool, const Vector3<S>&, const S&,     \
                                        GripAdaptationState<S>&, const S&);                                           \
  template Vector3<S> updateLoadCompensation<S>(const LoadCompensationOptions<S>&, bool, const Vector3<S>&, const S&, \
                                                LoadCompensationState<S>&);

INHAND_INSTANTIATE_SCALAR_STAGES(float)
INHAND_INSTANTIATE_SCALAR_STAGES(double)
INHAND_INSTANTIATE_STAGES(float, 5, 5)
INHAND_INSTANTIATE_STAGES(double, 5, 5)
INHAND_INSTANTIATE_STAGES(double, 4, 4)
INHAND_INSTANTIATE_STAGES(double, 3, 4)
INHAND_INSTANTIATE_STAGES(double, Dynamic, Dynamic)

// The autodiff scalar of the tests: the stages and the math that compile for
// it (the whole controller does not yet: clamp() and the ?: of some kernels
// meet Eigen's autodiff expression types).
using AD = inhand_test::AD;
INHAND_INSTANTIATE_SCALAR_STAGES(AD)
template struct SlipState<AD, 5>;
template bool updateSlip<AD, 5, 5>(const GripAdaptationOptions<AD>&, const HandData<AD, 5, 5>&, const AD&,
                                   const Pose<AD>&, bool, SlipState<AD, 5>&);
INHAND_INSTANTIATE_ESTIMATION(AD, 5, 5)
template std::uint32_t limitCommand<AD>(const HandModel<AD, 5, 5>::JointVector&,
                                        const HandModel<AD, 5, 5>::JointVector&,
                                        const HandModel<AD, 5, 5>::JointVector&,
                                        const HandModel<AD, 5, 5>::JointVector&,
                                        const HandModel<AD, 5, 5>::JointVector&,
                                        const HandModel<AD, 5, 5>::JointVector&, const AD&,
                                        HandModel<AD, 5, 5>::JointVector&, HandModel<AD, 5, 5>::JointVector&);
template bool ldltSolve<AD, 3>(const Eigen::MatrixBase<Eigen::Matrix<AD, 3, 3>>&,
                               const Eigen::MatrixBase<Eigen::Matrix<AD, 3, 1>>&, Eigen::Matrix<AD, 3, 1>&, AD&);
template AD principalMinorSum3<AD>(const Matrix3<AD>&);
template bool psdEigenvalues3<AD>(const Matrix3<AD>&, Vector3<AD>&);
template void hestenesSvd<AD, 3, 5>(BoundedColsMatrix<AD, 3, 5>&, Eigen::Matrix<AD, 3, 3>&, Eigen::Matrix<AD, 3, 1>&);
template int boxQp<AD, 5>(const Eigen::MatrixBase<BoundedMatrix<AD, 5, 5>>&,
                          const Eigen::MatrixBase<BoundedVector<AD, 5>>&,
                          const Eigen::MatrixBase<BoundedVector<AD, 5>>&,
                          const Eigen::MatrixBase<BoundedVector<AD, 5>>&, BoundedVector<AD, 5>&);

template class HierarchicalController<float, 5, 5>;
template class HierarchicalController<double, 5, 5>;
template class HierarchicalController<double, 4, 4>;
template class HierarchicalController<double, 3, 4>;
template class HierarchicalController<double, Dynamic, Dynamic>;
template class HierarchicalController<float, Dynamic, Dynamic>;

}  // namespace inhand

namespace {

template <typename S, int F, int J>
constexpr bool refusesATemporaryModel() {
  using Controller = inhand::HierarchicalController<S, F, J>;
  using Model = typename Controller::Model;
  using Config = typename Controller::Options;
  return std::is_constructible<Controller, const Model&, const Config&>::value &&
         std::is_constructible<Controller, Model&, const Config&>::value &&
         !std::is_constructible<Controller, Model&&, const Config&>::value &&
         !std::is_constructible<Controller, const Model&&, const Config&>::value &&
         !std::is_constructible<Controller, Model, Config>::value;
}
static_assert(refusesATemporaryModel<double, 5, 5>(), "a controller holds a reference to its model");
static_assert(refusesATemporaryModel<float, 5, 5>(), "a controller holds a reference to its model");
static_assert(refusesATemporaryModel<double, inhand::Dynamic, inhand::Dynamic>(),
              "a controller holds a reference to its model");

TEST(Instantiation, EveryScalarAndSizingCompiles) {
  // The work is done by the explicit instantiations above; one of them runs.
  const auto model = inhand::shadowHand<float>();
  inhand::HierarchicalController<float, 5, 5>::Options config(model);
  inhand::HierarchicalController<float, 5, 5> controller(model, config);
  inhand::HierarchicalController<float, 5, 5>::Input in(model);
  inhand::HierarchicalController<float, 5, 5>::Output out(model);
  in.q = model.neutralConfiguration();
  EXPECT_EQ(controller.step(in, out), inhand::ControllerStatus::kNoGrasp);
}

}  // namespace
