"""The campaign on a local Dask cluster (two workers, loopback) writes the
rows and the summary of the C++ campaign for the same seed."""
import csv
import os
import subprocess
import sys

import inhand_sim

ARGS = ["--trials", "4", "--seed", "5", "--engine", "mujoco", "--render-failures", "0", "--tasks", "translate,rotate"]


def rows(path):
    with open(path) as f:
        table = list(csv.DictReader(f))
    for r in table:
        r.pop("wall_s")  # the trial's wall time
    return table


def summary_lines(path):
    with open(path) as f:
        return [line for line in f if not line.startswith(("Command:", "Wall time", "Run:")) and "wall" not in line]


def test_dask_campaign_matches_the_cpp_campaign(tmp_path):
    cpp = subprocess.run([os.environ["INHAND_CAMPAIGN"], *ARGS, "--jobs", "2", "--out", str(tmp_path / "cpp")],
                         capture_output=True, text=True, timeout=600)
    assert cpp.returncode in (0, 1), cpp.stderr
    dask = subprocess.run([sys.executable, "-m", "inhand_sim.campaign", "--scheduler", "local", "--workers", "2", *ARGS,
                           "--out", str(tmp_path / "dask")], capture_output=True, text=True, timeout=600)
    print(dask.stdout, dask.stderr)
    assert dask.returncode == cpp.returncode
    assert "4/4 trials done" in dask.stdout
    assert rows(tmp_path / "dask" / "trials.csv") == rows(tmp_path / "cpp" / "trials.csv")
    assert summary_lines(tmp_path / "dask" / "summary.md") == summary_lines(tmp_path / "cpp" / "summary.md")


def test_run_trial_in_process_gives_the_campaigns_row(tmp_path):
    row = next(csv.reader([inhand_sim.run_trial(ARGS, 2)]))
    assert row[0] == "2" and row[1] == str(5 * 1000003 + 2) and len(row) == 36
    again = next(csv.reader([inhand_sim.run_trial(ARGS, 2)]))
    del row[27], again[27]  # wall_s
    assert row == again


def test_bad_options_exit_2(tmp_path):
    run = subprocess.run([sys.executable, "-m", "inhand_sim.campaign", "--faults", "meteor", "--out", str(tmp_path)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2
    assert "--faults: 'meteor'" in run.stderr
    run = subprocess.run([sys.executable, "-m", "inhand_sim.campaign", "--scheduler", "udp://x", "--out", str(tmp_path)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and "--scheduler" in run.stderr


def die_once(args, index, marker_dir, always=False):
    """Trial 1's worker process dies (once, or every time); others run."""
    marker = os.path.join(marker_dir, str(index))
    if index == 1 and (always or not os.path.exists(marker)):
        open(marker, "w").close()
        os._exit(3)
    return inhand_sim.run_trial(args, index)


def test_a_trial_whose_worker_died_runs_again(tmp_path, capsys):
    import functools
    import sys as _sys

    import cloudpickle
    import dask

    from inhand_sim import campaign
    cloudpickle.register_pickle_by_value(_sys.modules[__name__])  # the workers cannot import this test file
    args = ["--trials", "2"] + ARGS[2:] + ["--out", str(tmp_path / "retry")]
    status = campaign.main(["--workers", "2", *args], task=functools.partial(die_once, marker_dir=str(tmp_path)))
    assert status in (0, 1)
    assert os.path.exists(tmp_path / "1")  # its first worker died
    table = rows(tmp_path / "retry" / "trials.csv")
    assert [r["trial"] for r in table] == ["0", "1"] and "crashed" not in table[1]["reason"]
    expected = next(csv.reader([inhand_sim.run_trial(args, 1)]))
    del expected[27]  # wall_s
    assert list(table[1].values()) == expected
    # A trial that kills every worker it runs on is reported as crashed.
    with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
        status = campaign.main(["--workers", "2", *args[:-1], str(tmp_path / "dead")],
                               task=functools.partial(die_once, marker_dir=str(tmp_path), always=True))
    assert status == 1
    table = rows(tmp_path / "dead" / "trials.csv")
    assert table[1]["reason"] == "crashed (exit -1)" and table[0]["success"] in ("0", "1")
