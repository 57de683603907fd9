#!/usr/bin/python3
"""Python tutorial: the inhand controller in a loop, no physics engine.

What it teaches (docs/python.md):
  * load a hand (inhand.shadow_hand(); inhand.load_urdf() for your own),
  * build the controller once: options, one ControllerInput, one ControllerOutput,
  * each cycle write the measurements into the input's arrays in place
    (inp.q[:] = ..., inp.contact[f].point[:] = ...), call step(), send
    out.q_target to the servos, look at the status and the flags,
  * follow a trajectory (the paper's 5 mm translation along y and back).

The "hand" is a quasi-static spring model: ideal servos (the hand is where it
was commanded), each fingertip contact a linear spring between the pad and a
point on a free object, and the object's pose solved each cycle for static
equilibrium of the springs and gravity (Newton's method). Writes the plot of
the object's y against the plan to OUT/spring_grasp.png.

Run:  PYTHONPATH=build/python /usr/bin/python3 examples/python/spring_grasp.py [OUT]
Exit status 0 when the object followed the plan within 1 mm RMS.
"""
import os
import sys

import numpy as np

import inhand

STIFFNESS = 500.0  # N/m per contact
MASS = 0.05  # kg
GRAVITY = np.array([0.0, 0.0, -9.81])


def grasp_posture(model):
    """Fingers flexed, thumb turned toward them (the C++ tests' grasp pose)."""
    q = model.neutral_configuration()
    for f in ("FF", "MF", "RF", "LF"):
        q[model.joint_index(f + "J3")], q[model.joint_index(f + "J2")], q[model.joint_index(f + "J1")] = 0.8, 0.6, 0.4
    for joint, value in (("THJ5", 0.30), ("THJ4", 1.15), ("THJ3", 0.10), ("THJ2", 0.45), ("THJ1", 1.40)):
        q[model.joint_index(joint)] = value
    return q


def rotation(v):
    """exp of the rotation vector v (Rodrigues)."""
    angle = np.linalg.norm(v)
    if angle < 1e-12:
        return np.eye(3)
    k = v / angle
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * kx @ kx


class SpringHand:
    """Ideal servos and spring contacts on the pads of FF, MF, RF and TH."""

    def __init__(self, model, q, fingers, preload):
        self.model, self.q, self.fingers = model, q.copy(), fingers
        self.data = inhand.HandData(model)
        inhand.forward_kinematics(model, self.data, self.q)
        # Pad points in the distal link frames: the fingertip sphere's point facing the palm.
        self.tip_local = [model.fingers[f].fingertip_center - model.fingers[f].fingertip_radius * np.array([0, 1, 0])
                          for f in fingers]
        points = self.tip_points()
        self.position = points.mean(axis=0)
        self.rotation = np.eye(3)
        normals = [(self.position - p) / np.linalg.norm(self.position - p) for p in points]
        self.normal_local = normals
        # Each spring's object end sits preload / K inside the pad: it starts squeezed.
        self.object_local = [p + n * preload / STIFFNESS - self.position for p, n in zip(points, normals)]
        self.settle()

    def tip_points(self):
        return np.array([self.data.finger[f].links[-1].act(local) for f, local in zip(self.fingers, self.tip_local)])

    def forces(self, position, rotation):
        """The springs' forces on the object."""
        tips = self.tip_points()
        return np.array([STIFFNESS * (tip - (position + rotation @ local)) for tip, local in zip(tips, self.object_local)])

    def residual(self, position, rotation):
        f = self.forces(position, rotation)
        moment = sum(np.cross(rotation @ local, fk) for local, fk in zip(self.object_local, f))
        return np.concatenate([f.sum(axis=0) + MASS * GRAVITY, moment])

    def settle(self):
        """Static equilibrium of the object by Newton's method (numeric Jacobian)."""
        for _ in range(20):
            r0 = self.residual(self.position, self.rotation)
            if np.linalg.norm(r0) < 1e-12:
                break
            jac = np.empty((6, 6))
            for i in range(6):
                d = np.zeros(6)
                d[i] = 1e-7
                jac[:, i] = (self.residual(self.position + d[:3], rotation(d[3:]) @ self.rotation) - r0) / 1e-7
            step = np.linalg.solve(jac, -r0)
            self.position = self.position + step[:3]
            self.rotation = rotation(step[3:]) @ self.rotation

    def apply(self, q_target):
        self.q[:] = q_target
        inhand.forward_kinematics(self.model, self.data, self.q)
        self.settle()

    def measure(self, inp, time):
        """Writes q, the contacts and the object pose into the input, in place."""
        inp.q[:] = self.q
        inp.time = time
        inp.object_pose.translation[:] = self.position
        inp.object_pose.rotation[:] = self.rotation
        for c in inp.contact:
            c.valid = False
        for f, tip, normal_local, force in zip(self.fingers, self.tip_points(), self.normal_local,
                                               self.forces(self.position, self.rotation)):
            c = inp.contact[f]
            n = self.rotation @ normal_local
            c.valid, c.point[:], c.normal[:], c.force = True, tip, n, float(n @ force)


def main(out_dir):
    model = inhand.shadow_hand()
    hand = SpringHand(model, grasp_posture(model), fingers=[0, 1, 2, 4], preload=0.5)

    options = inhand.ControllerOptions(model)  # the library defaults: 1 N per finger
    controller = inhand.HierarchicalController(model, options)
    inp, out = inhand.ControllerInput(model), inhand.ControllerOutput(model)
    assert controller.set_start_command(hand.q)

    dt, hold = 0.001, 0.3
    start = inhand.Pose(hand.position, hand.rotation)
    plan = inhand.reciprocating_translation(start, hold, np.array([0.0, 1.0, 0.0]), 0.005, 1.0, 0.5)
    assert controller.set_trajectory(plan)
    times, y, y_plan, statuses = [], [], [], set()
    for k in range(int((hold + plan.duration) / dt)):
        t = k * dt
        hand.measure(inp, t)
        status = controller.step(inp, out)
        statuses.add(status)
        hand.apply(out.q_target)
        times.append(t)
        y.append(hand.position[1] - start.translation[1])
        y_plan.append(plan.evaluate(t).pose.translation[1] - start.translation[1])

    y, y_plan = np.array(y), np.array(y_plan)
    rms = float(np.sqrt(np.mean((y - y_plan) ** 2)))
    print(f"{len(times)} cycles, statuses {sorted(str(s) for s in statuses)}")
    print(f"object y: peak {1e3 * y.max():.2f} mm (plan 5.00 mm), tracking RMS {1e3 * rms:.3f} mm")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(times, 1e3 * y_plan, "k--", label="plan")
    ax.plot(times, 1e3 * y, label="object (spring model)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("y - y0 [mm]")
    ax.set_title("inhand from Python: the paper's translation, Shadow hand, 4 contacts")
    ax.legend()
    fig.tight_layout()
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "spring_grasp.png")
    fig.savefig(path, dpi=100)
    print(f"wrote {path}")
    ok = rms < 1e-3 and all(s.usable for s in statuses)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "results/python"))
