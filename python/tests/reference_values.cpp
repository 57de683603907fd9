// The C++ side of python/tests/test_agreement.py: forward kinematics, contact
// Jacobians, the hand IK, the force planner and three controller cycles of the
// run-time-sized Shadow hand on fixed inputs, printed as JSON. The Python test
// builds the same inputs through the bindings and compares.
//
// The inputs (the test repeats them): q_i = neutral_i + 0.01 (i mod 5) - 0.02;
// contacts on FF, MF and TH at their tip frames' origins, normals toward the
// three points' centroid, forces 0.8, 1.2 and 1.5 N; the object at the
// centroid; u = (0.01, -0.02, 0.005) m/s on every contact; dt = 1 ms.
#include <cstdio>
#include <vector>

#include <inhand/inhand.hpp>
#include <nlohmann/json.hpp>

namespace {

using Model = inhand::HandModel<double, inhand::Dynamic, inhand::Dynamic>;

std::vector<double> vec(const Eigen::Ref<const Eigen::MatrixXd>& m) {  // column-major order
  return std::vector<double>(m.data(), m.data() + m.size());
}

}  // namespace

int main() {
  const Model model = inhand::shadowHand<double>().resized<inhand::Dynamic, inhand::Dynamic>();
  Eigen::VectorXd q = model.neutralConfiguration();
  for (int i = 0; i < model.nq(); ++i) q[i] += 0.01 * (i % 5) - 0.02;
  nlohmann::json out;

  inhand::HandData<double, inhand::Dynamic, inhand::Dynamic> data(model);
  out["fk_status"] = int(inhand::forwardKinematics(model, data, q));
  for (const auto& f : data.finger) {
    out["tip_translation"].push_back(vec(f.tip.translation));
    out["tip_rotation"].push_back(vec(f.tip.rotation));
  }
  const std::vector<int> fingers{0, 1, 4};
  const std::vector<double> forces{0.8, 1.2, 1.5};
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int f : fingers) centroid += data.finger[std::size_t(f)].tip.translation / 3.0;
  std::vector<Eigen::Vector3d> normals;
  for (int f : fingers) {
    const Eigen::Vector3d p = data.finger[std::size_t(f)].tip.translation;
    normals.push_back((centroid - p).normalized());
    out["set_contact_status"].push_back(int(inhand::setContact(model, data, f, p, normals.back())));
  }
  out["jacobian_status"] = int(inhand::computeContactJacobians(model, data));
  for (int f : fingers) out["jacobian"].push_back(vec(data.finger[std::size_t(f)].jacobian));
  inhand::computeHandJacobian(model, data);
  out["hand_jacobian"] = vec(data.hand_jacobian);

  inhand::HandIkOptions<double, inhand::Dynamic, inhand::Dynamic> ik_options(model);
  inhand::HandIkResult<double, inhand::Dynamic, inhand::Dynamic> ik(model);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * model.numFingers());
  for (int f : fingers) u.segment<3>(3 * f) = Eigen::Vector3d(0.01, -0.02, 0.005);
  out["ik_status"] =
      int(inhand::solveHandIk(model, data, u, q, 0.001, ik_options, ik_options.enabled, ik_options.actuation, ik));
  out["ik_qdot"] = vec(ik.qdot);
  out["ik_q_target"] = vec(ik.q_target);

  inhand::ForcePlannerOptions<double> planner;
  inhand::ForcePlanInput<double, inhand::Dynamic> plan(3);
  for (std::size_t k = 0; k < 3; ++k) {
    plan.active[k] = true;
    plan.normal[k] = normals[k];
    plan.point[k] = data.finger[std::size_t(fingers[k])].tip.translation;
    plan.desired[k] = forces[k];
  }
  plan.reference_point = centroid;
  inhand::ForcePlanResult<double, inhand::Dynamic> planned(3);
  out["plan_status"] = int(inhand::planContactForces(planner, plan, planned));
  out["plan_targets"] = std::vector<double>(planned.target.begin(), planned.target.end());
  out["plan_residual"] = vec(planned.residual_force);

  inhand::HierarchicalController<double, inhand::Dynamic, inhand::Dynamic> controller(
      model, inhand::ControllerOptions<double, inhand::Dynamic, inhand::Dynamic>(model));
  inhand::ControllerInput<double, inhand::Dynamic, inhand::Dynamic> in(model);
  inhand::ControllerOutput<double, inhand::Dynamic, inhand::Dynamic> result(model);
  in.q = q;
  in.object_pose.translation = centroid;
  for (std::size_t k = 0; k < 3; ++k) {
    auto& c = in.contact[std::size_t(fingers[k])];
    c.valid = true;
    c.point = plan.point[k];
    c.normal = normals[k];
    c.force = forces[k];
  }
  for (int cycle = 0; cycle < 3; ++cycle) {
    in.time = 0.001 * cycle;
    nlohmann::json step;
    step["status"] = int(controller.step(in, result));
    step["flags"] = result.flags;
    step["q_target"] = vec(result.q_target);
    step["qdot"] = vec(result.qdot);
    for (const auto& f : result.finger) step["force_target"].push_back(f.force_target);
    out["controller"].push_back(step);
  }
  std::puts(out.dump().c_str());
  return 0;
}
