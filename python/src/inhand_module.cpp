// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The `inhand` Python module: the library's run-time-sized double
// instantiation (hand models, forward kinematics, contact frames and
// Jacobians, the hand IK, the force planner, the hierarchical controller) and
// the fixed-size Shadow and Allegro controllers. Vectors and matrices that
// step() reads and writes are NumPy views of the C++ storage (no copy per
// call); everything else converts on access.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <inhand/inhand.hpp>
#ifdef INHAND_PY_WITH_URDF
#include <inhand/io/urdf.hpp>
#endif

namespace py = pybind11;

namespace {

using inhand::Dynamic;
using Model = inhand::HandModel<double, Dynamic, Dynamic>;
using Data = inhand::HandData<double, Dynamic, Dynamic>;
using FingerData = Data::Finger;
using Pose = inhand::Pose<double>;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// --- NumPy views of C++ storage ------------------------------------------------

/// A 1-D view of @p n doubles at @p data, kept alive by @p owner.
py::array vectorView(const double* data, Eigen::Index n, py::handle owner, bool writeable) {
  py::array a(py::dtype::of<double>(), {py::ssize_t(n)}, {py::ssize_t(sizeof(double))}, data, owner);
  if (!writeable) py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// A 2-D view of the column-major @p rows x @p cols doubles at @p data.
py::array matrixView(const double* data, Eigen::Index rows, Eigen::Index cols, py::handle owner, bool writeable) {
  py::array a(py::dtype::of<double>(), {py::ssize_t(rows), py::ssize_t(cols)},
              {py::ssize_t(sizeof(double)), py::ssize_t(sizeof(double) * rows)}, data, owner);
  if (!writeable) py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// Copies @p value into @p target, which keeps its size (ValueError otherwise).
template <typename Target>
void assignSized(Target& target, const Eigen::Ref<const Eigen::VectorXd>& value, const char* what) {
  if (value.size() != target.size())
    throw py::value_error(std::string(what) + ": expected " + std::to_string(target.size()) + " values, got " +
                          std::to_string(value.size()));
  target = value;
}

/// A read-write NumPy property for an Eigen vector member: get returns a view
/// (x.q[:] = ... writes in place), set copies with a size check.
template <typename Class, typename Member>
void vectorProperty(py::class_<Class>& cls, const char* name, Member Class::*member, const char* doc) {
  cls.def_property(
      name,
      [member](py::object self) {
        auto& v = self.cast<Class&>().*member;
        return vectorView(v.data(), v.size(), self, true);
      },
      [member, name](Class& self, const Eigen::Ref<const Eigen::VectorXd>& value) {
        assignSized(self.*member, value, name);
      },
      doc);
}

/// A read-only NumPy view property for an Eigen vector member.
template <typename Class, typename Member>
void vectorReadonly(py::class_<Class>& cls, const char* name, Member Class::*member, const char* doc) {
  cls.def_property_readonly(
      name,
      [member](py::object self) {
        const auto& v = self.cast<const Class&>().*member;
        return vectorView(v.data(), v.size(), self, false);
      },
      doc);
}

/// A list of references to the elements of a std::vector member (each kept
/// alive by @p self): x.contact[0].force = 2 writes into x.
template <typename Element, typename Vector>
py::list elementList(Vector& items, py::handle self) {
  py::list out;
  for (auto& item : items) out.append(py::cast(&item, py::return_value_policy::reference_internal, self));
  return out;
}

std::string flagNames(std::uint32_t flags) {
  std::string out;
  for (int i = 0; i < inhand::kControllerFlagCount; ++i)
    if (flags & (1u << i))
      out += (out.empty() ? "" : "|") + std::string(inhand::toString(inhand::ControllerFlag(1u << i)));
  return out;
}

/// Binds HandIkOptions of one size as @p name.
template <typename IkOptions>
void bindIkOptions(py::module_& m, const char* name) {
  using ModelType = typename IkOptions::Model;
  py::class_<IkOptions> ik_options(m, name, "Weights and options of the hand IK, sized for a model.");
  ik_options.def(py::init([](const ModelType& model) { return IkOptions(model); }), py::arg("model"))
      .def_readwrite("options", &IkOptions::options, "Shared WdlsOptions.")
      .def_property(
          "task_weights",
          [](const IkOptions& o) {
            Eigen::MatrixXd w(Eigen::Index(o.task_weights.size()), 3);
            for (std::size_t f = 0; f < o.task_weights.size(); ++f)
              w.row(Eigen::Index(f)) = o.task_weights[f].transpose();
            return w;
          },
          [](IkOptions& o, const Eigen::MatrixXd& w) {
            if (w.rows() != Eigen::Index(o.task_weights.size()) || w.cols() != 3)
              throw py::value_error("task_weights: expected " + std::to_string(o.task_weights.size()) + " x 3");
            for (std::size_t f = 0; f < o.task_weights.size(); ++f)
              o.task_weights[f] = w.row(Eigen::Index(f)).transpose();
          },
          "W_x per finger, F x 3 (a copy; assign to change).")
      .def_property(
          "enabled", [](const IkOptions& o) { return std::vector<bool>(o.enabled.begin(), o.enabled.end()); },
          [](IkOptions& o, const std::vector<bool>& e) {
            if (e.size() != o.enabled.size())
              throw py::value_error("enabled: expected " + std::to_string(o.enabled.size()) + " values");
            for (std::size_t f = 0; f < e.size(); ++f) o.enabled[f] = e[f];
          },
          "Per finger: False makes it inactive (a copy; assign to change).")
      .def_readwrite("use_couplings", &IkOptions::use_couplings, "Solve in actuated coordinates.");
  vectorProperty(ik_options, "joint_weights", &IkOptions::joint_weights, "Base W_q per joint, > 0 (a view).");
}

// --- the controllers, one binding for every size --------------------------------

template <typename Controller>
struct ControllerTypes {
  using Options = typename Controller::Options;
  using Input = typename Controller::Input;
  using Output = typename Controller::Output;
  using Trajectory = typename Controller::Trajectory;
  using ModelType = typename Controller::Model;
};

/// Binds Options, Input, Output and the controller for one instantiation
/// (prefix: "" for the run-time-sized one, "Shadow" / "Allegro" for the
/// fixed-size ones).
template <typename Controller>
void bindController(py::module_& m, const std::string& prefix, const char* model_doc) {
  using T = ControllerTypes<Controller>;
  using Options = typename T::Options;
  using Input = typename T::Input;
  using Output = typename T::Output;
  using ModelType = typename T::ModelType;

  py::class_<Options> options(m, (prefix + "ControllerOptions").c_str(),
                              ("Settings of the " + prefix + "HierarchicalController (C++ ControllerOptions); " +
                               model_doc + ". Sub-settings are views: o.planner.max_force = 10 changes o.")
                                  .c_str());
  options
      .def(py::init([](const ModelType& model) { return Options(model); }), py::arg("model"),
           "The library defaults for the model: 1 N per finger, the general force planner, velocity feed-forward.")
      .def_static(
          "paper", [](const ModelType& model) { return Options::paper(model); }, py::arg("model"),
          "The paper's position law on the defaults: kPp = 0.3, no feed-forward, rotation clipped at 1 rad/s.")
      .def_readwrite("period", &Options::period, "Nominal control period [s]: dt of the first cycle.")
      .def_readwrite("max_period", &Options::max_period, "Larger dt is rejected (INVALID_TIME_STEP) [s].")
      .def_readwrite("min_period", &Options::min_period, "Smaller dt is rejected (INVALID_TIME_STEP) [s].")
      .def_readwrite("max_sensor_age", &Options::max_sensor_age,
                     "Measurements stamped longer ago than this are stale (STALE_INPUT) [s].")
      .def_property(
          "desired_force",
          [](py::object self) {
            auto& v = self.cast<Options&>().desired_force;
            return vectorView(v.data(), Eigen::Index(v.size()), self, true);
          },
          [](Options& self, const Eigen::Ref<const Eigen::VectorXd>& value) {
            if (std::size_t(value.size()) != self.desired_force.size())
              throw py::value_error("desired_force: expected " + std::to_string(self.desired_force.size()) +
                                    " values, got " + std::to_string(value.size()));
            for (std::size_t i = 0; i < self.desired_force.size(); ++i) self.desired_force[i] = value[Eigen::Index(i)];
          },
          "Desired grip force per finger [N] (a view).")
      .def_property_readonly(
          "gains",
          [](py::object self) {
            return elementList<inhand::CompositeGains<double>>(self.cast<Options&>().gains, self);
          },
          "Per finger: the composite law's gains (CompositeGains, views into these options).")
      .def_readwrite("planner", &Options::planner, "Force planner settings.")
      .def_readwrite("motion", &Options::motion, "Object correction speed limits.")
      .def_readwrite("ik", &Options::ik, "The hand IK's settings and weights.")
      .def_readwrite("monitor", &Options::monitor, "State monitor thresholds.")
      .def_readwrite("grip", &Options::grip, "Grip adaptation (off by default).")
      .def_readwrite("load", &Options::load, "Load compensation (off by default).")
      .def_readwrite("estimation", &Options::estimation, "Object-state estimation for time-stamped poses.")
      .def_readwrite("max_contact_force", &Options::max_contact_force,
                     "Measured forces above this are rejected as absurd [N].")
      .def_readwrite("max_contact_offset", &Options::max_contact_offset,
                     "Contact points farther than this from their tip frame are rejected [m].")
      .def_readwrite("max_object_distance", &Options::max_object_distance,
                     "Object positions farther than this from the contacts' centroid are rejected [m].")
      .def_readwrite("joint_limit_tolerance", &Options::joint_limit_tolerance,
                     "Measured angles within this of a limit count as inside [rad].")
      .def_readwrite("max_command_lead", &Options::max_command_lead,
                     "Joint commands are kept within this of the measured angles [rad].")
      .def_readwrite("force_rigid_rejection", &Options::force_rigid_rejection,
                     "Share of the force loop's rigid object motion removed, in [0, 1].")
      .def_readwrite("velocity_feedforward", &Options::velocity_feedforward,
                     "The plan's own motion moves the contacts at gain 1; kPp acts on the error alone.");

  py::class_<Input> input(m, (prefix + "ControllerInput").c_str(),
                          "Everything step() reads (C++ ControllerInput). q, points and normals are views: "
                          "write them in place (inp.q[:] = q) to avoid a copy per cycle.");
  input.def(py::init([](const ModelType& model) { return Input(model); }), py::arg("model"),
            "Sized for the model: q = 0, no contacts.");
  vectorProperty(input, "q", &Input::q, "Measured joint angles [rad] (a view).");
  input
      .def_property_readonly(
          "contact",
          [](py::object self) {
            return elementList<inhand::ContactMeasurement<double>>(self.cast<Input&>().contact, self);
          },
          "Per finger: the contact measurement (ContactMeasurement, views into this input).")
      .def_readwrite("object_pose", &Input::object_pose, "Measured object pose in R.")
      .def_readwrite("object_pose_time", &Input::object_pose_time,
                     "When object_pose was captured [s]; NaN (default): exact and fresh.")
      .def_readwrite("object_pose_valid", &Input::object_pose_valid, "False: no pose this cycle.")
      .def_readwrite("time", &Input::time, "[s], increasing.")
      .def_readwrite("sensor_time", &Input::sensor_time,
                     "When the measurements were taken [s]; NaN (default): no staleness check.");

  py::class_<Output> output(m, (prefix + "ControllerOutput").c_str(),
                            "Everything step() writes (C++ ControllerOutput). Its arrays are read-only views that "
                            "the next step() overwrites: copy them to keep them.");
  output.def(py::init([](const ModelType& model) { return Output(model); }), py::arg("model"), "Sized for the model.");
  vectorReadonly(output, "q_target", &Output::q_target, "Joint position targets for the servos [rad].");
  vectorReadonly(output, "qdot", &Output::qdot, "Joint velocities from the IK [rad/s].");
  vectorReadonly(output, "actuator_target", &Output::actuator_target,
                 "The command in actuated coordinates, A q_target [rad].");
  output
      .def_property_readonly(
          "finger",
          [](py::object self) { return elementList<inhand::FingerOutput<double>>(self.cast<Output&>().finger, self); },
          "Per finger: what it did (FingerOutput).")
      .def_readonly("desired", &Output::desired, "Desired object pose and twist used.")
      .def_readonly("object_error", &Output::object_error, "Desired minus measured object pose.")
      .def_readonly("object_step", &Output::object_step, "The (clipped) correction requested this cycle.")
      .def_readonly("error_change", &Output::error_change,
                    "object_error minus the last cycle's (with FingerMotionOptions.derivative_time > 0).")
      .def_readonly("planned_step", &Output::planned_step, "The plan's own motion over this cycle.")
      .def_readonly("residual_force", &Output::residual_force, "The planner's sum f n minus load_force [N].")
      .def_readonly("load_force", &Output::load_force, "The resultant asked of the planner [N].")
      .def_readonly("estimated_pose", &Output::estimated_pose, "The estimator's object pose in R.")
      .def_readonly("estimate_valid", &Output::estimate_valid, "estimated_pose holds an estimate.")
      .def_readonly("active_contacts", &Output::active_contacts, "Fingers in contact and controlled.")
      .def_readonly("grip_scale", &Output::grip_scale, "Factor on the desired forces (grip adaptation).")
      .def_readonly("status", &Output::status, "Most severe problem (step()'s return).")
      .def_readonly("ik_status", &Output::ik_status, "The hand IK's status this cycle.")
      .def_readonly("flags", &Output::flags, "Flag bits: everything noticed (see flag_names()).");

  py::class_<Controller> controller(
      m, (prefix + "HierarchicalController").c_str(),
      ("The reactive in-hand manipulation controller (C++ HierarchicalController); " + std::string(model_doc) +
       ". step() never allocates and never raises: problems are its status.")
          .c_str());
  controller
      .def(py::init([](const ModelType& model, const Options& o) { return new Controller(model, o); }),
           py::arg("model"), py::arg("options"), py::keep_alive<1, 2>(),
           "Raises ValueError for an invalid model. The controller keeps the model alive.")
      .def("step", &Controller::step, py::arg("input"), py::arg("output"),
           "One control cycle: reads input, writes output; returns the ControllerStatus (also output.status). "
           "Safe for any input: output is finite and q_target inside the joint limits.")
      .def(
          "run_cycles",
          [](Controller& c, Input& in, Output& out, int cycles, double dt) {
            inhand::ControllerStatus s = out.status;
            for (int k = 0; k < cycles; ++k) {
              s = c.step(in, out);
              in.time += dt;
            }
            return s;
          },
          py::arg("input"), py::arg("output"), py::arg("cycles"), py::arg("dt"),
          "step() `cycles` times on the same input, in C++, advancing input.time by dt after each; returns the "
          "last status (a batch of cycles, and the baseline of benchmarks/python/bench_step.py).")
      .def("reset", &Controller::reset, "Forgets all state: integrals, contacts, the command, time, trajectory.")
      .def(
          "set_start_command",
          [](Controller& c, const Eigen::Ref<const Eigen::VectorXd>& q) { return c.setStartCommand(q); },
          py::arg("q_command"),
          "The joint command the servos hold now, for the first step(). False for a wrong size or NaN/Inf.")
      .def("set_trajectory", &Controller::setTrajectory, py::arg("trajectory"),
           "Follows the trajectory from now on; False (nothing changed) when it is not valid.")
      .def("hold_pose", &Controller::holdPose, py::arg("pose"), "Holds the pose from now on; False for an invalid one.")
      .def_property_readonly(
          "trajectory", [](const Controller& c) { return typename T::Trajectory(c.trajectory()); },
          "The current trajectory (a copy).")
      .def_property(
          "options", [](Controller& c) -> Options& { return c.options(); },
          [](Controller& c, const Options& o) { c.options() = o; }, "Settings (a view; may be changed between steps).");
}

/// Binds one compile-time-sized hand as @p prefix: its model type
/// (PrefixHandModel), the factory @p factory_name returning @p make(), its IK
/// options and its controller (PrefixHierarchicalController and the rest).
template <int Fingers, int MaxJoints, typename Make>
void bindFixedHand(py::module_& m, const std::string& prefix, const char* factory_name, Make make) {
  using FixedModel = inhand::HandModel<double, Fingers, MaxJoints>;
  m.def(factory_name, make,
        ("The " + prefix + " hand as the fixed-size model of " + prefix + "HierarchicalController.").c_str());
  py::class_<FixedModel>(m, (prefix + "HandModel").c_str(), ("The " + prefix + " hand, compile-time sized.").c_str())
      .def_property_readonly("nq", &FixedModel::nq)
      .def_property_readonly("num_fingers", &FixedModel::numFingers)
      .def(
          "dynamic", [](const FixedModel& h) { return h.template resized<Dynamic, Dynamic>(); },
          "The same hand as a run-time-sized HandModel.");
  bindIkOptions<inhand::HandIkOptions<double, Fingers, MaxJoints>>(m, (prefix + "HandIkOptions").c_str());
  bindController<inhand::HierarchicalController<double, Fingers, MaxJoints>>(
      m, prefix, ("fixed size: the " + prefix + " hand").c_str());
}

}  // namespace

PYBIND11_MODULE(inhand, m) {
  m.doc() =
      "inhand: reactive in-hand manipulation of unknown objects (Li, Haschke, Ritter, Bolder). The library's "
      "run-time-sized double instantiation: hand models, forward kinematics, contact Jacobians, the hand IK, "
      "the force planner and the hierarchical controller (docs/python.md).";
  m.attr("__version__") = inhand::kVersionString;

  // --- statuses and flags ---------------------------------------------------------
  py::enum_<inhand::Status>(m, "Status", "Outcome of a kernel: 0 ok, > 0 usable but degraded, < 0 rejected.")
      .value("OK", inhand::Status::kOk)
      .value("INACTIVE", inhand::Status::kInactive)
      .value("INVALID_NORMAL", inhand::Status::kInvalidNormal)
      .value("DAMPED", inhand::Status::kDamped)
      .value("VELOCITY_LIMITED", inhand::Status::kVelocityLimited)
      .value("NON_FINITE_INPUT", inhand::Status::kNonFiniteInput)
      .value("SIZE_MISMATCH", inhand::Status::kSizeMismatch)
      .value("INVALID_INDEX", inhand::Status::kInvalidIndex)
      .value("INVALID_PARAMETER", inhand::Status::kInvalidParameter)
      .value("NUMERICAL_FAILURE", inhand::Status::kNumericalFailure)
      .def_property_readonly("usable", [](inhand::Status s) { return inhand::isUsable(s); })
      .def_property_readonly("description", [](inhand::Status s) { return std::string(inhand::toString(s)); });
  using CS = inhand::ControllerStatus;
  py::enum_<CS>(m, "ControllerStatus", "Outcome of one control cycle (its most severe problem).")
      .value("OK", CS::kOk)
      .value("DAMPED", CS::kDamped)
      .value("VELOCITY_LIMITED", CS::kVelocityLimited)
      .value("INVALID_OBJECT_POSE", CS::kInvalidObjectPose)
      .value("CONTACT_LOST", CS::kContactLost)
      .value("NO_GRASP", CS::kNoGrasp)
      .value("JOINT_OUT_OF_LIMITS", CS::kJointOutOfLimits)
      .value("INVALID_CONTACT", CS::kInvalidContact)
      .value("STALE_INPUT", CS::kStaleInput)
      .value("NON_FINITE_INPUT", CS::kNonFiniteInput)
      .value("SIZE_MISMATCH", CS::kSizeMismatch)
      .value("INVALID_TIME_STEP", CS::kInvalidTimeStep)
      .value("IK_FAILURE", CS::kIkFailure)
      .def_property_readonly("usable", [](CS s) { return inhand::isUsable(s); })
      .def_property_readonly("description", [](CS s) { return std::string(inhand::toString(s)); });
  py::enum_<inhand::ControllerFlag> flag(m, "Flag", py::arithmetic(),
                                         "ControllerOutput.flags bits (combine with |, test with &).");
  for (int i = 0; i < inhand::kControllerFlagCount; ++i) {
    const auto f = inhand::ControllerFlag(1u << i);
    std::string name = inhand::toString(f);
    for (char& c : name) c = (c == ' ' || c == '-') ? '_' : char(std::toupper(static_cast<unsigned char>(c)));
    flag.value(name.c_str(), f);
  }
  m.def(
      "flag_names", [](std::uint32_t flags) { return flagNames(flags); }, py::arg("flags"),
      "The names of the set bits of a flags word, joined by '|' (empty for none).");

  // --- poses ----------------------------------------------------------------------
  py::class_<Pose> pose(m, "Pose", "A rigid transform: rotation (3 x 3) and translation (3), both views.");
  pose.def(py::init<>(), "The identity.")
      .def(py::init([](const Vec3& t, const Mat3& r) {
             Pose p;
             p.translation = t;
             p.rotation = r;
             return p;
           }),
           py::arg("translation"), py::arg("rotation") = Mat3::Identity())
      .def_static(
          "from_matrix",
          [](const Eigen::Matrix4d& h) {
            Pose p;
            p.rotation = h.topLeftCorner<3, 3>();
            p.translation = h.topRightCorner<3, 1>();
            return p;
          },
          py::arg("matrix"), "From a 4 x 4 homogeneous matrix.")
      .def_static(
          "from_quaternion",
          [](const Vec3& t, double w, double x, double y, double z) {
            return inhand::poseFromQuaternion(t, w, x, y, z);
          },
          py::arg("translation"), py::arg("w"), py::arg("x"), py::arg("y"), py::arg("z"),
          "From a translation and a unit quaternion (w, x, y, z).")
      .def_property(
          "translation",
          [](py::object self) { return vectorView(self.cast<Pose&>().translation.data(), 3, self, true); },
          [](Pose& p, const Vec3& t) { p.translation = t; }, "[m] (a view)")
      .def_property(
          "rotation", [](py::object self) { return matrixView(self.cast<Pose&>().rotation.data(), 3, 3, self, true); },
          [](Pose& p, const Mat3& r) { p.rotation = r; }, "Rotation matrix (a view).")
      .def(
          "matrix",
          [](const Pose& p) {
            Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
            h.topLeftCorner<3, 3>() = p.rotation;
            h.topRightCorner<3, 1>() = p.translation;
            return h;
          },
          "The 4 x 4 homogeneous matrix (a copy).")
      .def("inverse", &Pose::inverse)
      .def(
          "act", [](const Pose& p, const Vec3& x) -> Vec3 { return p.act(x); }, py::arg("point"),
          "The point mapped by the transform: R x + t.")
      .def("__mul__", [](const Pose& a, const Pose& b) { return a * b; })
      .def("__repr__", [](const Pose& p) {
        return "Pose(translation=[" + std::to_string(p.translation.x()) + ", " + std::to_string(p.translation.y()) +
               ", " + std::to_string(p.translation.z()) + "])";
      });

  // --- hand models ------------------------------------------------------------------
  py::class_<inhand::RevoluteJoint<double>>(m, "Joint", "One revolute joint of a model (read-only copy).")
      .def_readonly("name", &inhand::RevoluteJoint<double>::name)
      .def_readonly("link_name", &inhand::RevoluteJoint<double>::link_name)
      .def_readonly("origin", &inhand::RevoluteJoint<double>::origin)
      .def_readonly("axis", &inhand::RevoluteJoint<double>::axis)
      .def_readonly("lower", &inhand::RevoluteJoint<double>::lower)
      .def_readonly("upper", &inhand::RevoluteJoint<double>::upper)
      .def_readonly("velocity_limit", &inhand::RevoluteJoint<double>::velocity_limit)
      .def_readonly("effort_limit", &inhand::RevoluteJoint<double>::effort_limit)
      .def_readonly("link_mass", &inhand::RevoluteJoint<double>::link_mass);
  using Chain = Model::ChainType;
  py::class_<Chain>(m, "Finger", "One finger chain of a model.")
      .def_readonly("name", &Chain::name)
      .def_property_readonly(
          "joints",
          [](const Chain& c) { return std::vector<inhand::RevoluteJoint<double>>(c.joints.begin(), c.joints.end()); })
      .def_readonly("tip", &Chain::tip, "Tip frame in the distal link frame.")
      .def_property_readonly(
          "fingertip_center", [](const Chain& c) -> Vec3 { return c.fingertip.center; },
          "Centre of the fingertip contact sphere, distal link frame [m].")
      .def_property_readonly(
          "fingertip_radius", [](const Chain& c) { return c.fingertip.radius; }, "Its radius [m].")
      .def_property_readonly("num_joints", &Chain::numJoints);

  py::class_<Model>(m, "HandModel",
                    "The constant description of a hand (run-time sized). q is ordered: mount joints, then each "
                    "finger's joints from the palm outward.")
      .def_readonly("name", &Model::name)
      .def_readonly("root_name", &Model::root_name)
      .def_readonly("palm_name", &Model::palm_name)
      .def_property_readonly("fingers",
                             [](const Model& h) { return std::vector<Chain>(h.fingers.begin(), h.fingers.end()); })
      .def_property_readonly("finger_names",
                             [](const Model& h) {
                               std::vector<std::string> out;
                               for (const auto& c : h.fingers) out.push_back(c.name);
                               return out;
                             })
      .def_property_readonly("joint_names",
                             [](const Model& h) {
                               std::vector<std::string> out;
                               for (const auto& j : h.mount) out.push_back(j.name);
                               for (const auto& c : h.fingers)
                                 for (const auto& j : c.joints) out.push_back(j.name);
                               return out;
                             })
      .def_property_readonly("nq", &Model::nq, "Number of joints.")
      .def_property_readonly("num_fingers", &Model::numFingers)
      .def_property_readonly("num_mount_joints", &Model::numMountJoints)
      .def_property_readonly("num_actuators", &Model::numActuators)
      .def("finger_offset", &Model::fingerOffset, py::arg("finger"), "Index in q of the finger's first joint.")
      .def("joint_index", &Model::jointIndex, py::arg("name"), "Index in q of a joint by name, -1 if none.")
      .def("finger_index", &Model::fingerIndex, py::arg("name"), "Index of a finger by name, -1 if none.")
      .def("lower_limits", [](const Model& h) -> Eigen::VectorXd { return h.lowerLimits(); })
      .def("upper_limits", [](const Model& h) -> Eigen::VectorXd { return h.upperLimits(); })
      .def("velocity_limits", [](const Model& h) -> Eigen::VectorXd { return h.velocityLimits(); })
      .def(
          "neutral_configuration", [](const Model& h) -> Eigen::VectorXd { return h.neutralConfiguration(); },
          "The middle of every joint's range [rad].")
      .def("validate", &Model::validate, "What is wrong with the model (empty: nothing).")
      .def("__repr__", [](const Model& h) {
        return "HandModel('" + h.name + "', fingers=" + std::to_string(h.numFingers()) +
               ", nq=" + std::to_string(h.nq()) + ")";
      });
  m.def(
      "shadow_hand",
      [](bool with_wrist) {
        inhand::ShadowHandOptions o;
        o.with_wrist = with_wrist;
        return inhand::shadowHand<double>(o).resized<Dynamic, Dynamic>();
      },
      py::arg("with_wrist") = false,
      "The Shadow Dexterous Hand E3M5 (right): FF, MF, RF, LF, TH; 22 joints (24 with the wrist).");
  m.def(
      "allegro_hand", []() { return inhand::allegroHand<double>().resized<Dynamic, Dynamic>(); },
      "The Allegro hand (right): FF, MF, RF, TH; 16 joints.");
#ifdef INHAND_PY_WITH_URDF
  py::register_exception<inhand::UrdfError>(m, "UrdfError", PyExc_ValueError);
  m.def(
      "load_urdf",
      [](const std::string& path, const std::vector<std::string>& fingertips, const std::string& palm_link) {
        inhand::UrdfOptions o;
        o.palm_link = palm_link;
        return inhand::handModelFromUrdfFile<double>(path, fingertips, o);
      },
      py::arg("path"), py::arg("fingertip_links"), py::arg("palm_link") = "",
      "A hand model from a URDF file: one finger per fingertip link, each the chain from the palm link "
      "(default the root). Raises UrdfError naming the link or joint at fault.");
  m.def(
      "shadow_hand_urdf",
      [](const std::string& path) { return inhand::handModelFromUrdfFile<double>(path, inhand::shadowHandUrdfSpec()); },
      py::arg("path"), "The Shadow hand from a URDF (sr_description's fingertips and palm).");
  m.def(
      "allegro_hand_urdf",
      [](const std::string& path) {
        return inhand::handModelFromUrdfFile<double>(path, inhand::allegroHandUrdfSpec());
      },
      py::arg("path"), "The Allegro hand from a URDF.");
  m.attr("URDF_DIR") = INHAND_URDF_DIR;
#endif

  // --- kinematics -------------------------------------------------------------------
  py::class_<FingerData>(m, "FingerData", "One finger's kinematics after forward_kinematics() (views into HandData).")
      .def_property_readonly(
          "links", [](const FingerData& f) { return std::vector<Pose>(f.link.begin(), f.link.end()); },
          "Pose of each joint's child link in R (copies).")
      .def_property_readonly(
          "axes", [](const FingerData& f) { return std::vector<Vec3>(f.axis.begin(), f.axis.end()); },
          "Each joint's unit axis in R (copies).")
      .def_readonly("tip", &FingerData::tip, "The chain's tip frame in R.")
      .def_readonly("in_contact", &FingerData::in_contact)
      .def_readonly("normal_valid", &FingerData::normal_valid)
      .def_readonly("contact_frame", &FingerData::contact_frame, "Contact frame in R (z along the normal).")
      .def_readonly("contact_point", &FingerData::contact_point, "[m], in R.")
      .def_readonly("contact_normal", &FingerData::contact_normal, "Unit normal, fingertip into object; 0 if none.")
      .def_property_readonly(
          "jacobian",
          [](py::object self) {
            const auto& j = self.cast<const FingerData&>().jacobian;
            return matrixView(j.data(), j.rows(), j.cols(), self, false);
          },
          "3 x n translational Jacobian of the contact point (a view).")
      .def_property_readonly(
          "frame_jacobian",
          [](py::object self) {
            const auto& j = self.cast<const FingerData&>().frame_jacobian;
            return matrixView(j.data(), j.rows(), j.cols(), self, false);
          },
          "6 x n Jacobian of the contact frame, linear rows first (a view).");
  py::class_<Data>(m, "HandData", "The kinematics workspace of one model: link frames, contacts, Jacobians.")
      .def(py::init([](const Model& model) { return Data(model); }), py::arg("model"))
      .def_property_readonly(
          "finger", [](py::object self) { return elementList<FingerData>(self.cast<Data&>().finger, self); },
          "Per finger (FingerData views).")
      .def_readonly("palm", &Data::palm, "Palm pose in R.")
      .def_property_readonly(
          "hand_jacobian",
          [](py::object self) {
            const auto& j = self.cast<const Data&>().hand_jacobian;
            return matrixView(j.data(), j.rows(), j.cols(), self, false);
          },
          "(3 F) x nq block-diagonal contact Jacobian (compute_hand_jacobian(); a view).");
  m.def(
      "forward_kinematics",
      [](const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
        return inhand::forwardKinematics(model, data, q);
      },
      py::arg("model"), py::arg("data"), py::arg("q"),
      "Link, tip and contact frames at q. Returns OK, SIZE_MISMATCH or NON_FINITE_INPUT (data unchanged).");
  m.def(
      "set_contact",
      [](const Model& model, Data& data, int finger, const Vec3& point, const Vec3& normal) {
        return inhand::setContact(model, data, finger, point, normal);
      },
      py::arg("model"), py::arg("data"), py::arg("finger"), py::arg("point"), py::arg("normal") = Vec3::Zero(),
      "Attaches a contact at point (in R) with its normal (fingertip into object) to the finger's distal link. "
      "Returns OK, INVALID_NORMAL (point kept), INVALID_INDEX or NON_FINITE_INPUT.");
  m.def(
      "clear_contact", [](Data& data, int finger) { inhand::clearContact(data, finger); }, py::arg("data"),
      py::arg("finger"), "Detaches the finger's contact.");
  m.def(
      "compute_contact_jacobians",
      [](const Model& model, Data& data) { return inhand::computeContactJacobians(model, data); }, py::arg("model"),
      py::arg("data"), "Every finger's contact Jacobians (zero without a contact).");
  m.def(
      "compute_hand_jacobian", [](const Model& model, Data& data) { inhand::computeHandJacobian(model, data); },
      py::arg("model"), py::arg("data"), "Assembles data.hand_jacobian from the finger Jacobians.");

  // --- the hand IK --------------------------------------------------------------------
  py::enum_<inhand::WdlsMethod>(m, "WdlsMethod")
      .value("CHOLESKY", inhand::WdlsMethod::kCholesky)
      .value("SVD", inhand::WdlsMethod::kSvd);
  py::enum_<inhand::DampingMode>(m, "DampingMode")
      .value("CONSTANT", inhand::DampingMode::kConstant)
      .value("ADAPTIVE", inhand::DampingMode::kAdaptive);
  using WO = inhand::WdlsOptions<double>;
  py::class_<WO>(m, "WdlsOptions", "Options of the per-finger weighted damped least-squares solve.")
      .def(py::init<>())
      .def_readwrite("method", &WO::method)
      .def_readwrite("damping", &WO::damping)
      .def_readwrite("lambda_", &WO::lambda, "CONSTANT: damping [m].")
      .def_readwrite("lambda_max", &WO::lambda_max, "ADAPTIVE: damping at sigma_min = 0 [m].")
      .def_readwrite("singular_region", &WO::singular_region, "ADAPTIVE: damping only below this sigma_min [m].")
      .def_readwrite("joint_limit_weighting", &WO::joint_limit_weighting)
      .def_readwrite("max_joint_weight", &WO::max_joint_weight)
      .def_readwrite("velocity_limits", &WO::velocity_limits)
      .def_readwrite("pinv_tolerance", &WO::pinv_tolerance);
  using WR = inhand::WdlsResult<double, 3>;
  py::class_<WR>(m, "WdlsResult", "One finger's IK report.")
      .def_readonly("status", &WR::status)
      .def_readonly("damped", &WR::damped)
      .def_readonly("velocity_limited", &WR::velocity_limited)
      .def_readonly("joint_limited", &WR::joint_limited)
      .def_readonly("lambda_", &WR::lambda)
      .def_readonly("velocity_scale", &WR::velocity_scale)
      .def_readonly("singular_values", &WR::singular_values)
      .def_readonly("manipulability", &WR::manipulability);
  bindIkOptions<inhand::HandIkOptions<double, Dynamic, Dynamic>>(m, "HandIkOptions");
  using IkOptions = inhand::HandIkOptions<double, Dynamic, Dynamic>;
  using IkResult = inhand::HandIkResult<double, Dynamic, Dynamic>;
  py::class_<IkResult> ik_result(m, "HandIkResult", "Output of solve_hand_ik(), sized for a model.");
  ik_result.def(py::init([](const Model& model) { return IkResult(model); }), py::arg("model"))
      .def_property_readonly("finger",
                             [](py::object self) { return elementList<WR>(self.cast<IkResult&>().finger, self); });
  vectorReadonly(ik_result, "qdot", &IkResult::qdot, "Joint velocities [rad/s].");
  vectorReadonly(ik_result, "q_target", &IkResult::q_target, "q + qdot dt clamped into the limits [rad].");
  m.def(
      "solve_hand_ik",
      [](const Model& model, const Data& data, const Eigen::Ref<const Eigen::VectorXd>& u,
         const Eigen::Ref<const Eigen::VectorXd>& q, double dt, const IkOptions& options, IkResult& result) {
        return inhand::solveHandIk(model, data, u, q, dt, options, options.enabled, options.actuation, result);
      },
      py::arg("model"), py::arg("data"), py::arg("u"), py::arg("q"), py::arg("dt"), py::arg("options"),
      py::arg("result"),
      "Per-finger WDLS of u (3 per finger, contact velocities in R [m/s]) on the contact Jacobians of data. "
      "Returns OK, INACTIVE or the first failure (SIZE_MISMATCH, INVALID_PARAMETER, NON_FINITE_INPUT); "
      "result is always finite and q_target inside the limits.");

  // --- the force planner ------------------------------------------------------------
  py::enum_<inhand::ForcePlannerType>(m, "ForcePlannerType")
      .value("OPPOSING", inhand::ForcePlannerType::kOpposing, "The paper's: the opposing finger balances the others.")
      .value("GENERAL", inhand::ForcePlannerType::kGeneral, "Bounded least squares with zero resultant.");
  using FPO = inhand::ForcePlannerOptions<double>;
  py::class_<FPO>(m, "ForcePlannerOptions", "Parameters of plan_contact_forces().")
      .def(py::init<>())
      .def_readwrite("type", &FPO::type)
      .def_readwrite("opposing_finger", &FPO::opposing_finger)
      .def_readwrite("min_force_ratio", &FPO::min_force_ratio)
      .def_readwrite("min_force", &FPO::min_force, "[N]")
      .def_readwrite("max_force", &FPO::max_force, "[N]")
      .def_readwrite("balance_weight", &FPO::balance_weight)
      .def_readwrite("balance_moment", &FPO::balance_moment)
      .def_readwrite("moment_length", &FPO::moment_length, "[m]");
  m.def(
      "plan_contact_forces",
      [](const FPO& options, const Eigen::Ref<const Eigen::MatrixXd>& normals,
         const Eigen::Ref<const Eigen::VectorXd>& desired, const std::vector<bool>& active,
         const std::optional<Eigen::MatrixXd>& points, const Vec3& reference_point, const Vec3& resultant) {
        const Eigen::Index n = desired.size();
        if (normals.rows() != n || normals.cols() != 3 || Eigen::Index(active.size()) != n ||
            (points && (points->rows() != n || points->cols() != 3)))
          throw py::value_error("plan_contact_forces: normals (and points) must be n x 3, desired and active n long");
        inhand::ForcePlanInput<double, Dynamic> plan{int(n)};
        for (Eigen::Index i = 0; i < n; ++i) {
          const auto iu = std::size_t(i);
          plan.active[iu] = active[iu];
          plan.normal[iu] = normals.row(i).transpose();
          if (points) plan.point[iu] = points->row(i).transpose();
          plan.desired[iu] = desired[i];
        }
        plan.reference_point = reference_point;
        plan.resultant = resultant;
        inhand::ForcePlanResult<double, Dynamic> result{int(n)};
        const inhand::Status s = inhand::planContactForces(options, plan, result);
        Eigen::VectorXd target(n);
        for (Eigen::Index i = 0; i < n; ++i) target[i] = result.target[std::size_t(i)];
        return py::make_tuple(s, target, Vec3(result.residual_force), Vec3(result.residual_moment));
      },
      py::arg("options"), py::arg("normals"), py::arg("desired"), py::arg("active"), py::arg("points") = py::none(),
      py::arg("reference_point") = Vec3::Zero(), py::arg("resultant") = Vec3::Zero(),
      "Target normal forces for n contacts (normals n x 3, unit, fingertip into object). Returns "
      "(status, targets, residual_force, residual_moment).");

  // --- the controller's parts and the controller ------------------------------------
  using Gains = inhand::CompositeGains<double>;
  py::class_<Gains>(m, "CompositeGains", "Gains of the composite position/force law for one finger.")
      .def(py::init<>())
      .def_readwrite("kPp", &Gains::kPp, "Position gain [-].")
      .def_readwrite("kPf", &Gains::kPf, "Force proportional gain [m/(s N)].")
      .def_readwrite("kIf", &Gains::kIf, "Force integral gain [m/(s^2 N)].")
      .def_readwrite("max_force_speed", &Gains::max_force_speed, "Bound on the force part [m/s].");
  using FMO = inhand::FingerMotionOptions<double>;
  py::class_<FMO>(m, "FingerMotionOptions", "Object correction speed limits and derivative time.")
      .def(py::init<>())
      .def_readwrite("max_linear_speed", &FMO::max_linear_speed, "[m/s]")
      .def_readwrite("max_angular_speed", &FMO::max_angular_speed, "[rad/s]")
      .def_readwrite("derivative_time", &FMO::derivative_time,
                     "The correction acts on the pose error plus this times its rate [s] (0: none).");
  using SMO = inhand::StateMonitorOptions<double>;
  py::class_<SMO>(m, "StateMonitorOptions")
      .def(py::init<>())
      .def_readwrite("joint_limit_margin", &SMO::joint_limit_margin, "[rad]")
      .def_readwrite("min_singular_value", &SMO::min_singular_value, "[m]");
  using GAO = inhand::GripAdaptationOptions<double>;
  py::class_<GAO>(m, "GripAdaptationOptions", "Grip adaptation: raise the grip on slip or a position error.")
      .def(py::init<>())
      .def_readwrite("enabled", &GAO::enabled)
      .def_readwrite("position_error", &GAO::position_error, "[m]")
      .def_readwrite("rate", &GAO::rate, "[1/s]")
      .def_readwrite("slip_speed", &GAO::slip_speed, "[m/s]")
      .def_readwrite("slip_rate", &GAO::slip_rate, "[1/s]")
      .def_readwrite("slip_filter", &GAO::slip_filter, "[s]")
      .def_readwrite("contact_filter", &GAO::contact_filter, "[s]")
      .def_readwrite("max_scale", &GAO::max_scale)
      .def_readwrite("start_scale", &GAO::start_scale)
      .def_readwrite("relax_delay", &GAO::relax_delay, "[s]")
      .def_readwrite("relax_rate", &GAO::relax_rate, "[1/s]")
      .def_readwrite("relax_once", &GAO::relax_once)
      .def_readwrite("max_finger_force", &GAO::max_finger_force, "[N]");
  using LCO = inhand::LoadCompensationOptions<double>;
  py::class_<LCO>(m, "LoadCompensationOptions", "Load compensation: a resultant that carries the object's sag.")
      .def(py::init<>())
      .def_readwrite("enabled", &LCO::enabled)
      .def_readwrite("stiffness", &LCO::stiffness, "[N/m]")
      .def_readwrite("integral_gain", &LCO::integral_gain, "[N/(m s)]")
      .def_readwrite("max_force", &LCO::max_force, "[N]");
  using OEO = inhand::ObjectEstimationOptions<double>;
  py::class_<OEO>(m, "ObjectEstimationOptions", "The object estimator for time-stamped (camera) poses.")
      .def(py::init<>())
      .def_readwrite("gain", &OEO::gain)
      .def_readwrite("point_smoothing", &OEO::point_smoothing)
      .def_readwrite("max_position_jump", &OEO::max_position_jump, "[m]")
      .def_readwrite("max_rotation_jump", &OEO::max_rotation_jump, "[rad]")
      .def_readwrite("outliers_to_reset", &OEO::outliers_to_reset)
      .def_readwrite("min_spread", &OEO::min_spread, "[m]")
      .def_readwrite("twist_from_fingertips", &OEO::twist_from_fingertips);

  using CM = inhand::ContactMeasurement<double>;
  py::class_<CM> contact(m, "ContactMeasurement", "One finger's contact measurement, in R.");
  contact.def(py::init<>()).def_readwrite("valid", &CM::valid, "A contact is sensed on this finger.");
  contact
      .def_property(
          "point", [](py::object self) { return vectorView(self.cast<CM&>().point.data(), 3, self, true); },
          [](CM& c, const Vec3& p) { c.point = p; }, "Contact point [m] (a view).")
      .def_property(
          "normal", [](py::object self) { return vectorView(self.cast<CM&>().normal.data(), 3, self, true); },
          [](CM& c, const Vec3& n) { c.normal = n; }, "Normal, fingertip into object (a view).")
      .def_readwrite("force", &CM::force, "Normal force magnitude [N].");
  using CV = inhand::ContactVelocity<double>;
  py::class_<CV>(m, "ContactVelocity", "A contact's velocity command and its parts [m/s].")
      .def_readonly("position_part", &CV::position_part)
      .def_readonly("force_part", &CV::force_part)
      .def_readonly("total", &CV::total)
      .def_readonly("force_error", &CV::force_error, "f^t - f [N].")
      .def_readonly("saturated", &CV::saturated);
  using FM = inhand::FingerMonitor<double>;
  py::class_<FM>(m, "FingerMonitor", "The state monitor's report for one finger.")
      .def_readonly("joint_limit_distance", &FM::joint_limit_distance, "[rad]")
      .def_readonly("closest_joint", &FM::closest_joint)
      .def_readonly("min_singular_value", &FM::min_singular_value, "[m]")
      .def_readonly("manipulability", &FM::manipulability)
      .def_readonly("in_contact", &FM::in_contact)
      .def_readonly("limit_near", &FM::limit_near);
  using FO = inhand::FingerOutput<double>;
  py::class_<FO>(m, "FingerOutput", "What one finger did this cycle.")
      .def_readonly("active", &FO::active)
      .def_readonly("force_measured", &FO::force_measured, "[N]")
      .def_readonly("force_target", &FO::force_target, "[N]")
      .def_readonly("force_integral", &FO::force_integral, "[N s]")
      .def_readonly("slip_speed", &FO::slip_speed, "[m/s]")
      .def_readonly("contact_target", &FO::contact_target, "c* [m]")
      .def_readonly("velocity", &FO::velocity)
      .def_readonly("ik", &FO::ik)
      .def_readonly("monitor", &FO::monitor);
  using TS = inhand::TrajectorySample<double>;
  py::class_<TS>(m, "TrajectorySample", "A desired object pose and twist.")
      .def_readonly("pose", &TS::pose)
      .def_readonly("linear_velocity", &TS::linear_velocity, "[m/s]")
      .def_readonly("angular_velocity", &TS::angular_velocity, "[rad/s]");
  using PE = inhand::PoseError<double>;
  py::class_<PE>(m, "PoseError", "Desired minus measured object pose.")
      .def_readonly("translation", &PE::translation, "[m]")
      .def_readonly("rotation", &PE::rotation, "log(R_d R_o^T) [rad]");
  using OS = inhand::ObjectStep<double>;
  py::class_<OS>(m, "ObjectStep", "An object correction over one cycle.")
      .def_readonly("translation", &OS::translation, "[m]")
      .def_readonly("rotation", &OS::rotation, "[rad]")
      .def_readonly("clipped", &OS::clipped);

  using Traj = inhand::ObjectTrajectory<double, 16>;
  py::class_<Traj>(m, "ObjectTrajectory", "A piecewise object trajectory (at most 16 segments), absolute times.")
      .def(py::init<const Pose&, double>(), py::arg("start"), py::arg("t0"))
      .def_static("hold", &Traj::hold, py::arg("pose"), "Holds the pose forever.")
      .def(
          "move_to", [](Traj& t, const Pose& p, double d) -> Traj& { return t.moveTo(p, d); }, py::arg("pose"),
          py::arg("duration"), py::return_value_policy::reference_internal, "Appends a move (returns self).")
      .def(
          "move_about",
          [](Traj& t, const Pose& p, double d, const Vec3& pivot) -> Traj& { return t.moveTo(p, d, pivot); },
          py::arg("pose"), py::arg("duration"), py::arg("pivot"), py::return_value_policy::reference_internal,
          "Appends a move rotating about pivot (returns self).")
      .def(
          "hold_for", [](Traj& t, double d) -> Traj& { return t.holdFor(d); }, py::arg("duration"),
          py::return_value_policy::reference_internal, "Appends a pause (returns self).")
      .def("evaluate", &Traj::evaluate, py::arg("t"))
      .def_property_readonly("end_pose", &Traj::endPose)
      .def_property_readonly("start_time", &Traj::startTime)
      .def_property_readonly("duration", &Traj::duration)
      .def_property_readonly("num_segments", &Traj::numSegments)
      .def("valid", &Traj::valid);
  m.def(
      "reciprocating_translation",
      [](const Pose& start, double t0, const Vec3& axis, double amplitude, double move_time, double hold_time) {
        return inhand::reciprocatingTranslation<double, 16>(start, t0, axis, amplitude, move_time, hold_time);
      },
      py::arg("start"), py::arg("t0"), py::arg("axis"), py::arg("amplitude"), py::arg("move_time"),
      py::arg("hold_time"), "The paper's translate-and-return along a unit axis.");
  m.def(
      "rotate_and_return",
      [](const Pose& start, double t0, const Vec3& axis, const Vec3& pivot, double angle, double move_time,
         double hold_time) {
        return inhand::rotateAndReturn<double, 16>(start, t0, axis, pivot, angle, move_time, hold_time);
      },
      py::arg("start"), py::arg("t0"), py::arg("axis"), py::arg("pivot"), py::arg("angle"), py::arg("move_time"),
      py::arg("hold_time"), "The paper's rotate-and-return about an axis through a pivot.");

  bindController<inhand::HierarchicalController<double, Dynamic, Dynamic>>(m, "", "run-time sized, any hand");
  bindFixedHand<5, 5>(m, "Shadow", "shadow_hand_fixed", [] { return inhand::shadowHand<double>(); });
  bindFixedHand<4, 4>(m, "Allegro", "allegro_hand_fixed", [] { return inhand::allegroHand<double>(); });
}
