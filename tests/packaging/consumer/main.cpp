// A consumer of the installed or vendored inhand package: computes the Shadow
// hand's first-finger tip at the zero pose and checks it against the reference.
#include <cmath>
#include <cstdio>

#include <inhand/inhand.hpp>

int main() {
  const auto model = inhand::shadowHand<double>();
  inhand::HandData<double, 5, 5> data(model);
  if (inhand::forwardKinematics(model, data, model.neutralConfiguration()) != inhand::Status::kOk) return 1;
  const Eigen::Vector3d tip = data.finger[inhand::kShadowFF].tip.translation;
  std::printf("FF tip at q=0: %.5f %.5f %.5f\n", tip.x(), tip.y(), tip.z());
  return (tip - Eigen::Vector3d(0.033, 0.0, 0.191)).norm() < 1e-9 ? 0 : 2;
}
