"""inhand_sim: an experiment from a config dict gives what paper_experiment
gives for the same command line; bad configs are refused as the command line
refuses them; a campaign draws the C++ campaign's trials."""
import json
import os
import subprocess

import numpy as np
import pytest

import inhand_sim

CONFIG = {"engine": "mujoco", "object": "sphere", "task": "hold", "duration": 0.3, "noise": "paper", "seed": 4}


def test_config_args():
    assert inhand_sim.config_args({"object": "box", "mass": 0.08, "paper_law": True, "camera": False}) == [
        "--object", "box", "--mass", "0.08", "--paper-law"]
    assert inhand_sim.config_args(["--task", "rotate"]) == ["--task", "rotate"]


@pytest.mark.parametrize("config, message", [
    ({"mass": 1e-9, "object": "box"}, r"--mass: M = 1e-0?9 is outside \[0.001, 2\] kg"),
    ({"task": "juggle"}, "juggle"),
    ({"box": [0.1, 0.1, 0.1], "object": "sphere"}, "--box does not apply to --object sphere"),
    ({"out": "elsewhere"}, "--out is not an experiment setting"),
    ({"no_such_option": 1}, "no-such-option"),
])
def test_bad_configs_are_refused(config, message):
    with pytest.raises(ValueError, match=message):
        inhand_sim.run_experiment(config)


def test_experiment_matches_paper_experiment(tmp_path):
    result = inhand_sim.run_experiment(CONFIG, log=True)
    assert result["ok"] and result["verdict"]["pass"], result["verdict"]["summary"]
    assert [c["name"] for c in result["verdict"]["checks"]][:2] == ["grasped", "not dropped"]
    log = result["log"]
    assert len(log["time"]) > 200 and np.all(np.diff(log["time"]) > 0)
    assert {"obj_x", "obj_y", "obj_z", "f0_force"} <= set(log)
    # The same command line through the demo program.
    demo = os.path.join(os.path.dirname(os.environ["INHAND_CAMPAIGN"]), "paper_experiment")
    run = subprocess.run([demo, *inhand_sim.config_args(CONFIG), "--out", str(tmp_path)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    with open(tmp_path / "summary.json") as f:
        summary = json.load(f)
    for key in ("ok", "dropped", "phases", "grip", "hidden_contacts", "bad_outputs", "flags_seen", "worst_status"):
        if key in summary:
            assert strip_timing(result[key]) == strip_timing(summary[key]), key
    cpp_log = np.loadtxt(tmp_path / "log.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(cpp_log[:, 0], log["time"])
    np.testing.assert_array_equal(cpp_log[:, 3], log["obj_y"])


def strip_timing(value):
    """value without its wall-clock fields (real-time factors)."""
    if isinstance(value, dict):
        return {k: strip_timing(v) for k, v in value.items() if "real_time" not in k and "wall" not in k}
    if isinstance(value, list):
        return [strip_timing(v) for v in value]
    return value


def test_draw_trials_are_the_campaigns(tmp_path):
    args = ["--trials", "3", "--first", "1", "--seed", "11", "--engine", "mujoco"]
    trials = inhand_sim.draw_trials(args)
    assert [t["index"] for t in trials] == [1, 2, 3]
    assert all(t["seed"] == 11 * 1000003 + t["index"] for t in trials)
    assert all("--engine" in t["args"] and 0.01 <= t["mass"] <= 0.5 for t in trials)
    with pytest.raises(ValueError, match="--faults: 'meteor'"):
        inhand_sim.draw_trials(["--faults", "meteor"])
