#!/usr/bin/python3
"""The cost of calling the controller from Python: step() from a Python loop
against the same cycles run in C++ (HierarchicalController.run_cycles()), on
one input (the Shadow hand, contacts on FF, MF and TH), for the run-time-sized
and the fixed-size controller. The overhead per call is the difference of the
medians (docs/performance.md, "Python").

Run:  PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/bench_step.py [--cycles N] [--repeats R]
"""
import argparse
import statistics
import time

import numpy as np

import inhand


def grasp(model, input_type):
    data = inhand.HandData(model)
    q = model.neutral_configuration()
    inhand.forward_kinematics(model, data, q)
    fingers = [0, 1, model.num_fingers - 1]
    points = [data.finger[f].tip.translation.copy() for f in fingers]
    centroid = sum(points) / len(points)
    inp = input_type
    inp.q[:] = q
    inp.object_pose.translation[:] = centroid
    for f, p in zip(fingers, points):
        c = inp.contact[f]
        c.valid, c.point[:], c.normal[:], c.force = True, p, (centroid - p) / np.linalg.norm(centroid - p), 1.0
    return inp, q


def measure(label, model, dynamic_model, controller_type, options_type, input_type, output_type, cycles, repeats):
    controller = controller_type(model, options_type(model))
    inp, q = grasp(dynamic_model, input_type(model))
    out = output_type(model)
    dt = 0.001

    def cpp():
        t0 = time.perf_counter()
        controller.run_cycles(inp, out, cycles, dt)
        return (time.perf_counter() - t0) / cycles

    def python_step():
        step = controller.step
        t = inp.time
        t0 = time.perf_counter()
        for _ in range(cycles):
            step(inp, out)
            t += dt
            inp.time = t
        return (time.perf_counter() - t0) / cycles

    def python_io():  # and the joint angles in, the targets out
        step = controller.step
        t = inp.time
        target = np.empty(model.nq)
        t0 = time.perf_counter()
        for _ in range(cycles):
            inp.q[:] = q
            step(inp, out)
            target[:] = out.q_target
            t += dt
            inp.time = t
        return (time.perf_counter() - t0) / cycles

    cpp()  # warm up
    rows = {}
    for name, fn in (("C++ loop (run_cycles)", cpp), ("Python loop: step()", python_step),
                     ("Python loop: q in, step(), q_target out", python_io)):
        rows[name] = statistics.median(fn() for _ in range(repeats))
    base = rows["C++ loop (run_cycles)"]
    print(f"\n{label}: median of {repeats} runs of {cycles} cycles")
    print(f"| loop | per cycle [us] | over C++ [us] |\n|---|---:|---:|")
    for name, v in rows.items():
        print(f"| {name} | {1e6 * v:.2f} | {1e6 * (v - base):.2f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cycles", type=int, default=20000)
    parser.add_argument("--repeats", type=int, default=7)
    a = parser.parse_args()
    shadow = inhand.shadow_hand()
    measure("Shadow, run-time sized (HierarchicalController)", shadow, shadow, inhand.HierarchicalController,
            inhand.ControllerOptions, inhand.ControllerInput, inhand.ControllerOutput, a.cycles, a.repeats)
    measure("Shadow, fixed size (ShadowHierarchicalController)", inhand.shadow_hand_fixed(), shadow,
            inhand.ShadowHierarchicalController, inhand.ShadowControllerOptions, inhand.ShadowControllerInput,
            inhand.ShadowControllerOutput, a.cycles, a.repeats)


if __name__ == "__main__":
    main()
