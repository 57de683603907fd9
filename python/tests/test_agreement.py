"""The bindings agree with the C++ headers on the same inputs (see
reference_values.cpp, which prints the C++ results as JSON)."""
import json
import os
import subprocess

import numpy as np
import pytest

import inhand


@pytest.fixture(scope="module")
def reference():
    out = subprocess.run([os.environ["INHAND_PY_REFERENCE"]], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.fixture(scope="module")
def setup():
    model = inhand.shadow_hand()
    q = model.neutral_configuration()
    q += 0.01 * (np.arange(model.nq) % 5) - 0.02
    data = inhand.HandData(model)
    status = inhand.forward_kinematics(model, data, q)
    fingers = [0, 1, 4]
    points = [data.finger[f].tip.translation.copy() for f in fingers]
    centroid = sum(p / 3.0 for p in points)
    normals = [(centroid - p) / np.linalg.norm(centroid - p) for p in points]
    return dict(model=model, q=q, data=data, fk_status=status, fingers=fingers, points=points,
                centroid=centroid, normals=normals, forces=[0.8, 1.2, 1.5])


def column_major(a):
    return np.asarray(a).flatten(order="F")


def close(a, b):
    np.testing.assert_allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=1e-12, atol=1e-14)


def test_forward_kinematics(reference, setup):
    assert setup["fk_status"] == inhand.Status.OK
    assert int(setup["fk_status"]) == reference["fk_status"]
    for f, finger in enumerate(setup["data"].finger):
        close(finger.tip.translation, reference["tip_translation"][f])
        close(column_major(finger.tip.rotation), reference["tip_rotation"][f])


def test_contact_jacobians(reference, setup):
    model, data = setup["model"], setup["data"]
    statuses = [inhand.set_contact(model, data, f, p, n)
                for f, p, n in zip(setup["fingers"], setup["points"], setup["normals"])]
    assert [int(s) for s in statuses] == reference["set_contact_status"]
    assert int(inhand.compute_contact_jacobians(model, data)) == reference["jacobian_status"]
    for k, f in enumerate(setup["fingers"]):
        jac = data.finger[f].jacobian
        assert jac.shape == (3, model.fingers[f].num_joints)
        close(column_major(jac), reference["jacobian"][k])
    inhand.compute_hand_jacobian(model, data)
    assert data.hand_jacobian.shape == (3 * model.num_fingers, model.nq)
    close(column_major(data.hand_jacobian), reference["hand_jacobian"])


def test_hand_ik(reference, setup):
    model, data = setup["model"], setup["data"]
    for f, p, n in zip(setup["fingers"], setup["points"], setup["normals"]):
        inhand.set_contact(model, data, f, p, n)
    inhand.compute_contact_jacobians(model, data)
    options = inhand.HandIkOptions(model)
    result = inhand.HandIkResult(model)
    u = np.zeros(3 * model.num_fingers)
    for f in setup["fingers"]:
        u[3 * f:3 * f + 3] = [0.01, -0.02, 0.005]
    status = inhand.solve_hand_ik(model, data, u, setup["q"], 0.001, options, result)
    assert int(status) == reference["ik_status"]
    close(result.qdot, reference["ik_qdot"])
    close(result.q_target, reference["ik_q_target"])
    # Each active finger's contact moves toward u (within the joint limits and damping).
    for f in setup["fingers"]:
        off = model.finger_offset(f)
        n = model.fingers[f].num_joints
        moved = data.finger[f].jacobian @ result.qdot[off:off + n]
        assert np.linalg.norm(moved - u[3 * f:3 * f + 3]) < 0.5 * np.linalg.norm(u[3 * f:3 * f + 3])


def test_force_planner(reference, setup):
    status, targets, residual, _ = inhand.plan_contact_forces(
        inhand.ForcePlannerOptions(), np.array(setup["normals"]), np.array(setup["forces"]), [True] * 3,
        points=np.array(setup["points"]), reference_point=setup["centroid"])
    assert int(status) == reference["plan_status"]
    close(targets, reference["plan_targets"])
    close(residual, reference["plan_residual"])


def test_controller_cycles(reference, setup):
    model = setup["model"]
    controller = inhand.HierarchicalController(model, inhand.ControllerOptions(model))
    inp = inhand.ControllerInput(model)
    out = inhand.ControllerOutput(model)
    inp.q[:] = setup["q"]
    inp.object_pose.translation[:] = setup["centroid"]
    for f, p, n, force in zip(setup["fingers"], setup["points"], setup["normals"], setup["forces"]):
        c = inp.contact[f]
        c.valid = True
        c.point[:] = p
        c.normal[:] = n
        c.force = force
    for cycle, ref in enumerate(reference["controller"]):
        inp.time = 0.001 * cycle
        status = controller.step(inp, out)
        assert int(status) == ref["status"]
        assert status == out.status
        assert out.flags == ref["flags"]
        close(out.q_target, ref["q_target"])
        close(out.qdot, ref["qdot"])
        close([f.force_target for f in out.finger], ref["force_target"])
