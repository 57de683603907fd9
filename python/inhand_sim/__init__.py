"""inhand_sim: the simulated experiments of inhand from Python.

One experiment (the paper's, as paper_experiment runs it) from a config dict,
its result as a dict (summary.json's fields, the verdict, optionally the
per-cycle log as NumPy arrays); a campaign's trials drawn from a seed; one
trial run into its trials.csv row; and (inhand_sim.campaign) campaigns on a
Dask cluster. Every call runs the compiled C++ code of the applications: a
config is validated by paper_experiment's own parser (docs/options.md lists
the fields), a trial's row is the C++ campaign's.

    import inhand_sim
    r = inhand_sim.run_experiment({"object": "box", "task": "translate", "noise": "paper"}, log=True)
    r["verdict"]["pass"], r["phases"][1]["rms_task"], r["log"]["time"]
"""
import json
import os
import tempfile

from . import _core

__all__ = ["config_args", "run_experiment", "draw_trials", "run_trial", "experiment_options_markdown"]


def config_args(config):
    """The command line of a config: a dict {option: value} (option names as on
    the command line, without the dashes; '_' may stand for '-'; True for a
    flag, False or None to leave it out, lists joined by commas), or a list of
    arguments as given. Raises ValueError for anything paper_experiment refuses."""
    if isinstance(config, (list, tuple)):
        args = [str(a) for a in config]
    else:
        args = []
        for key, value in dict(config).items():
            option = "--" + str(key).replace("_", "-")
            if value is True:
                args.append(option)
            elif value is False or value is None:
                continue
            elif isinstance(value, (list, tuple)):
                args += [option, ",".join(str(v) for v in value)]
            else:
                args += [option, str(value)]
    for reserved in ("--out", "--from-summary", "--geometry", "--visualize"):
        if reserved in args:
            raise ValueError(f"{reserved} is not an experiment setting here (run_experiment returns the results)")
    _core.check_experiment_args(args)
    return args


def _read_log(path):
    import numpy as np
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def run_experiment(config, log=False):
    """Runs one experiment (a config as config_args() takes it) and returns
    summary.json's fields as a dict, plus "verdict" (pass, summary, checks) and,
    with log=True, "log": the per-cycle log's columns as NumPy arrays (the
    columns of docs/simulation.md's log.csv)."""
    args = config_args(config)
    if not log:
        summary, verdict = _core.run_experiment(args, "")
        result = json.loads(summary)
    else:
        with tempfile.TemporaryDirectory(prefix="inhand_sim_") as tmp:
            path = os.path.join(tmp, "log.csv")
            summary, verdict = _core.run_experiment(args, path)
            result = json.loads(summary)
            result["log"] = _read_log(path) if os.path.exists(path) and os.path.getsize(path) > 0 else {}
    result["verdict"] = json.loads(verdict)
    return result


def draw_trials(campaign_args):
    """The trials a campaign command line draws (a list of its arguments, e.g.
    ["--trials", "20", "--seed", "7"]): per trial its index, seed, the drawn
    object, task, sensing, fault, mass and friction, and its paper_experiment
    command line ("args"). Raises ValueError for options the campaign refuses."""
    return _core.draw_trials([str(a) for a in campaign_args])


def run_trial(campaign_args, index):
    """Runs trial `index` of the campaign in this process and returns its
    trials.csv row (the C++ campaign's trial and verdict code)."""
    return _core.run_trial([str(a) for a in campaign_args], int(index))


def experiment_options_markdown():
    """paper_experiment's options (the config fields) as a Markdown table."""
    return _core.experiment_options_markdown()
