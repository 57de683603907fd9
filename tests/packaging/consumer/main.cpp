// A consumer of the installed, vendored or fetched inhand package: computes the
// Shadow hand's first-finger tip at the zero pose and checks it against the
// reference, and checks the headers' version against the one the build expects.
#include <cmath>
#include <cstdio>
#include <cstring>

#include <inhand/inhand.hpp>

int main() {
#ifdef INHAND_EXPECTED_VERSION
  if (std::strcmp(inhand::kVersionString, INHAND_EXPECTED_VERSION) != 0) {
    std::printf("inhand/version.hpp says %s, the package %s\n", inhand::kVersionString, INHAND_EXPECTED_VERSION);
    return 3;
  }
#endif
  const auto model = inhand::shadowHand<double>();
  inhand::HandData<double, 5, 5> data(model);
  if (inhand::forwardKinematics(model, data, model.neutralConfiguration()) != inhand::Status::kOk) return 1;
  const Eigen::Vector3d tip = data.finger[inhand::kShadowFF].tip.translation;
  std::printf("inhand %s: FF tip at q=0: %.5f %.5f %.5f\n", inhand::kVersionString, tip.x(), tip.y(), tip.z());
  return (tip - Eigen::Vector3d(0.033, 0.0, 0.191)).norm() < 1e-9 ? 0 : 2;
}
