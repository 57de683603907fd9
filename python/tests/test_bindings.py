"""The bindings' behaviour: statuses for bad inputs at step() (as in C++),
exceptions at construction and for wrong sizes, NumPy views, lifetimes, and
the fixed-size controllers matching the run-time-sized one."""
import gc
import math
import os

import numpy as np
import pytest

import inhand


def grasp_input(model, data_model=None):
    """A controller input with contacts on the first two fingers and the last,
    at their tip frames, normals toward the centroid, 1 N each."""
    data = inhand.HandData(model)
    q = model.neutral_configuration()
    assert inhand.forward_kinematics(model, data, q) == inhand.Status.OK
    fingers = [0, 1, model.num_fingers - 1]
    points = [data.finger[f].tip.translation.copy() for f in fingers]
    centroid = sum(points) / len(points)
    inp = inhand.ControllerInput(model)
    inp.q[:] = q
    inp.object_pose.translation[:] = centroid
    for f, p in zip(fingers, points):
        c = inp.contact[f]
        c.valid = True
        c.point[:] = p
        c.normal[:] = (centroid - p) / np.linalg.norm(centroid - p)
        c.force = 1.0
    return inp


def run(controller, inp, out, cycles=5, dt=0.001):
    status = None
    for k in range(cycles):
        inp.time = k * dt
        status = controller.step(inp, out)
    return status


def assert_safe(model, out):
    assert np.all(np.isfinite(out.q_target)) and np.all(np.isfinite(out.qdot))
    assert np.all(out.q_target >= model.lower_limits()) and np.all(out.q_target <= model.upper_limits())


@pytest.fixture
def shadow():
    return inhand.shadow_hand()


def test_models():
    shadow = inhand.shadow_hand()
    assert (shadow.num_fingers, shadow.nq, shadow.num_actuators) == (5, 22, 18)
    assert shadow.finger_names == ["FF", "MF", "RF", "LF", "TH"]
    assert shadow.joint_index("THJ1") == 21 and shadow.joint_index("nope") == -1
    assert shadow.validate() == ""
    assert inhand.shadow_hand(with_wrist=True).nq == 24
    allegro = inhand.allegro_hand()
    assert (allegro.num_fingers, allegro.nq) == (4, 16)
    assert len(shadow.fingers[4].joints) == 5 and shadow.fingers[4].fingertip_radius > 0


def test_urdf_loads_the_shipped_hands_and_names_bad_files(tmp_path):
    urdf = os.path.join(inhand.URDF_DIR, "shadow_hand.urdf")
    model = inhand.shadow_hand_urdf(urdf)
    assert model.nq == 22
    builtin = inhand.shadow_hand()
    np.testing.assert_allclose(model.lower_limits(), builtin.lower_limits(), atol=1e-9)
    assert inhand.allegro_hand_urdf(os.path.join(inhand.URDF_DIR, "allegro_hand.urdf")).nq == 16
    with pytest.raises(inhand.UrdfError, match="cannot open URDF file"):
        inhand.load_urdf(str(tmp_path / "missing.urdf"), ["tip"])
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='r'><link name='a'/></robot>")
    with pytest.raises(ValueError, match="tip"):  # UrdfError is a ValueError
        inhand.load_urdf(str(bad), ["tip"])


def test_kinematics_statuses(shadow):
    data = inhand.HandData(shadow)
    assert inhand.forward_kinematics(shadow, data, np.zeros(3)) == inhand.Status.SIZE_MISMATCH
    q = shadow.neutral_configuration()
    q[2] = math.nan
    assert inhand.forward_kinematics(shadow, data, q) == inhand.Status.NON_FINITE_INPUT
    assert inhand.forward_kinematics(shadow, data, shadow.neutral_configuration()) == inhand.Status.OK
    p = data.finger[0].tip.translation
    assert inhand.set_contact(shadow, data, 7, p, [0, 0, 1]) == inhand.Status.INVALID_INDEX
    assert inhand.set_contact(shadow, data, 0, p, [0, 0, 0]) == inhand.Status.INVALID_NORMAL
    assert data.finger[0].in_contact and not data.finger[0].normal_valid
    assert inhand.set_contact(shadow, data, 0, [math.nan, 0, 0], [0, 0, 1]) == inhand.Status.NON_FINITE_INPUT
    assert not inhand.Status.NON_FINITE_INPUT.usable and inhand.Status.DAMPED.usable


def test_step_statuses_for_bad_input(shadow):
    controller = inhand.HierarchicalController(shadow, inhand.ControllerOptions(shadow))
    out = inhand.ControllerOutput(shadow)
    inp = grasp_input(shadow)
    assert run(controller, inp, out).usable
    # NaN joint angles: held, named, safe.
    inp.q[3] = math.nan
    inp.time += 0.001
    assert controller.step(inp, out) == inhand.ControllerStatus.NON_FINITE_INPUT
    assert out.flags & inhand.Flag.NON_FINITE_JOINTS
    assert_safe(shadow, out)
    inp.q[3] = shadow.neutral_configuration()[3]
    # Time going backwards.
    inp.time -= 0.01
    assert controller.step(inp, out) == inhand.ControllerStatus.INVALID_TIME_STEP
    assert_safe(shadow, out)
    # A NaN contact point is rejected; the command stays safe.
    inp.time += 0.02
    inp.contact[0].point[0] = math.nan
    status = controller.step(inp, out)
    assert status == inhand.ControllerStatus.INVALID_CONTACT
    assert "invalid contact" in inhand.flag_names(out.flags)
    assert_safe(shadow, out)
    # An output sized for another hand: held with SIZE_MISMATCH.
    allegro = inhand.allegro_hand()
    wrong = inhand.ControllerOutput(allegro)
    assert controller.step(inp, wrong) == inhand.ControllerStatus.SIZE_MISMATCH


def test_sizes_are_checked_on_assignment(shadow):
    inp = inhand.ControllerInput(shadow)
    with pytest.raises(ValueError, match="expected 22 values, got 3"):
        inp.q = np.zeros(3)
    options = inhand.ControllerOptions(shadow)
    with pytest.raises(ValueError, match="desired_force"):
        options.desired_force = [1.0, 2.0]
    with pytest.raises(TypeError):
        inhand.HierarchicalController(shadow, "not options")


def test_views_write_through_and_outputs_are_read_only(shadow):
    inp = inhand.ControllerInput(shadow)
    q = inp.q
    q[5] = 0.25
    assert inp.q[5] == 0.25
    inp.contact[2].force = 3.0
    inp.contact[2].normal[:] = [0, 1, 0]
    assert inp.contact[2].force == 3.0 and inp.contact[2].normal[1] == 1.0
    options = inhand.ControllerOptions(shadow)
    options.desired_force[:] = 2.0
    options.gains[1].kPp = 0.4
    options.planner.type = inhand.ForcePlannerType.OPPOSING
    options.ik.options.lambda_max = 0.01
    assert options.gains[1].kPp == 0.4 and options.planner.type == inhand.ForcePlannerType.OPPOSING
    assert options.ik.options.lambda_max == 0.01 and np.all(options.desired_force == 2.0)
    out = inhand.ControllerOutput(shadow)
    with pytest.raises(ValueError):
        out.q_target[0] = 1.0


def test_controller_keeps_its_model_alive():
    controller = inhand.HierarchicalController(inhand.shadow_hand(), inhand.ControllerOptions(inhand.shadow_hand()))
    gc.collect()
    model = inhand.shadow_hand()
    out = inhand.ControllerOutput(model)
    assert run(controller, grasp_input(model), out).usable
    assert_safe(model, out)


def test_fixed_size_controllers_match_the_run_time_sized_one():
    for fixed_model, dynamic_model, cls, opts, inp_cls, out_cls in [
        (inhand.shadow_hand_fixed(), inhand.shadow_hand(), inhand.ShadowHierarchicalController,
         inhand.ShadowControllerOptions, inhand.ShadowControllerInput, inhand.ShadowControllerOutput),
        (inhand.allegro_hand_fixed(), inhand.allegro_hand(), inhand.AllegroHierarchicalController,
         inhand.AllegroControllerOptions, inhand.AllegroControllerInput, inhand.AllegroControllerOutput),
    ]:
        dynamic = inhand.HierarchicalController(dynamic_model, inhand.ControllerOptions(dynamic_model))
        fixed = cls(fixed_model, opts(fixed_model))
        src = grasp_input(dynamic_model)
        inp = inp_cls(fixed_model)
        inp.q[:] = src.q
        inp.object_pose = src.object_pose
        for f in range(dynamic_model.num_fingers):
            c, s = inp.contact[f], src.contact[f]
            c.valid, c.point[:], c.normal[:], c.force = s.valid, s.point, s.normal, s.force
        out_d, out_f = inhand.ControllerOutput(dynamic_model), out_cls(fixed_model)
        sd, sf = run(dynamic, src, out_d), run(fixed, inp, out_f)
        assert sd == sf and sd.usable
        np.testing.assert_allclose(out_f.q_target, out_d.q_target, rtol=0, atol=1e-12)


def test_trajectory_and_hold(shadow):
    controller = inhand.HierarchicalController(shadow, inhand.ControllerOptions.paper(shadow))
    start = inhand.Pose([0.0, -0.05, 0.1])
    traj = inhand.reciprocating_translation(start, 0.0, np.array([0.0, 1.0, 0.0]), 0.005, 1.0, 0.5)
    assert traj.num_segments == 4 and traj.duration == pytest.approx(3.0)
    np.testing.assert_allclose(traj.evaluate(1.0).pose.translation, [0.0, -0.045, 0.1], atol=1e-12)
    assert controller.set_trajectory(traj)
    bad = inhand.Pose([math.nan, 0.0, 0.0])
    assert not controller.hold_pose(bad)
    assert controller.trajectory.num_segments == 4
    assert controller.hold_pose(start) and controller.trajectory.num_segments == 0
