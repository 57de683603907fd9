// Shared helpers of the inhand test suites: the scalar types under test, their
// tolerances, seeded random configurations and the hand configurations of the
// typed property suites.
#pragma once

#include <ostream>
#include <random>
#include <string>

#include <inhand/core/autodiff.hpp>
#include <inhand/inhand.hpp>

namespace inhand {
/// Prints a Status by name in GoogleTest messages.
inline void PrintTo(Status s, std::ostream* os) { *os << toString(s) << " (" << static_cast<int>(s) << ")"; }
}  // namespace inhand

namespace inhand_test {

/// Autodiff scalar used throughout the tests.
using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;

/// Tolerances per scalar: what a correct computation must reach.
template <typename Scalar>
struct Tol;
template <>
struct Tol<double> {
  static constexpr double kExact = 1e-12;      // analytic vs analytic
  static constexpr double kFiniteDiff = 1e-8;  // vs central differences (h = 1e-6)
};
template <>
struct Tol<float> {
  static constexpr double kExact = 2e-5;  // float round-off on ~0.2 m lever arms
  static constexpr double kFiniteDiff = 2e-5;
};
template <>
struct Tol<AD> : Tol<double> {};

/// A random joint vector inside the model's limits (uniform per joint).
template <typename Model>
Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937& rng) {
  const auto lo = model.lowerLimits();
  const auto hi = model.upperLimits();
  Eigen::VectorXd q(model.nq());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < model.nq(); ++i) {
    const double a = inhand::scalarValue(lo[i]);
    const double b = inhand::scalarValue(hi[i]);
    q[i] = a + (b - a) * u(rng);
  }
  return q;
}

/// A random unit vector.
inline Eigen::Vector3d randomUnitVector(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(n(rng), n(rng), n(rng));
  } while (v.norm() < 1e-3);
  return v.normalized();
}

/// Converts a double vector to another scalar's vector type.
template <typename Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, 1> castVector(const Eigen::VectorXd& v) {
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out[i] = Scalar(v[i]);
  return out;
}

/// Plain double matrix of any scalar matrix.
template <typename Derived>
Eigen::MatrixXd toDouble(const Eigen::MatrixBase<Derived>& m) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) out(i, j) = double(inhand::scalarValue(m.coeff(i, j)));
  return out;
}

enum class Hand { kShadow, kAllegro, kThreeFinger };

/// One entry of the typed suites: a scalar, a hand, and its size parameters.
template <typename Scalar_, Hand kHand, int Fingers, int MaxJoints>
struct HandConfig {
  using Scalar = Scalar_;
  using Model = inhand::HandModel<Scalar, Fingers, MaxJoints>;
  using Data = inhand::HandData<Scalar, Fingers, MaxJoints>;
  static constexpr Hand hand = kHand;
  /// The model in double (the reference) with this config's size parameters.
  static inhand::HandModel<double, Fingers, MaxJoints> makeDouble() {
    if constexpr (kHand == Hand::kShadow) {
      return inhand::shadowHand<double>().template resized<Fingers, MaxJoints>();
    } else if constexpr (kHand == Hand::kAllegro) {
      return inhand::allegroHand<double>().template resized<Fingers, MaxJoints>();
    } else {
      return inhand::threeFingerHand<double>().template resized<Fingers, MaxJoints>();
    }
  }
  /// The model under test.
  static Model make() { return makeDouble().template cast<Scalar>(); }
};

}  // namespace inhand_test
