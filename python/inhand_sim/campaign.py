"""The reliability campaign on a Dask cluster: one task per trial.

    python3 -m inhand_sim.campaign --scheduler local --trials 40 --seed 7 --out results/campaign_dask
    python3 -m inhand_sim.campaign --scheduler tcp://10.0.0.1:8786 --trials 2000 --engine mujoco --out big

Every other option is the C++ campaign's (build/apps/campaign --help; the
same parser checks them). Each trial runs the campaign's compiled trial code
(inhand_sim.run_trial) on a worker; its row goes to OUT/rows/<index>.csv as it
arrives, and the C++ report code writes OUT/trials.csv and OUT/summary.md, so
the output and the exit status are the C++ runner's (docs/reliability.md,
"Campaigns on several machines"). A trial whose worker dies is run again on
another worker (Dask's allowed failures, 3); one that kills every worker it
runs on is reported as crashed (exit -1).

--scheduler local starts a cluster of --workers processes (default: --jobs,
0 = the number of cores) on this machine, loopback only; tcp://HOST:PORT uses
a running scheduler (`dask-scheduler` and `dask-worker tcp://HOST:PORT
--nthreads 1` from Debian's python3-distributed on each host, each with
inhand's Python modules importable).
"""
import argparse
import os
import shlex
import sys
import time

import inhand_sim
from . import _core


def _parse(argv):
    parser = argparse.ArgumentParser(
        prog="python3 -m inhand_sim.campaign", add_help=False,
        description="The campaign's trials as Dask tasks; other options are the C++ campaign's (listed below).")
    parser.add_argument("--scheduler", default="local",
                        help="local (a cluster on this machine) or tcp://HOST:PORT of a running scheduler; "
                             "default local")
    parser.add_argument("--workers", type=int, default=None,
                        help="with --scheduler local: worker processes (default --jobs, 0: the cores)")
    parser.add_argument("-h", "--help", action="store_true", help="print this help and exit")
    ours, rest = parser.parse_known_args(argv)
    return parser, ours, rest


def main(argv=None, task=None):
    """Runs the campaign of argv (sys.argv[1:] by default); returns its exit
    status. task(campaign_args, index) runs one trial into its row
    (inhand_sim.run_trial by default; the tests wrap it)."""
    argv = sys.argv[1:] if argv is None else argv
    task = inhand_sim.run_trial if task is None else task
    parser, ours, rest = _parse(argv)
    if ours.help:
        parser.print_help()
        print("\ncampaign options:\n")
        print(_core.campaign_usage())
        return 0

    def fail(message):
        print(f"campaign: {message} (see --help)", file=sys.stderr)
        return 2

    try:
        settings = _core.campaign_settings(rest)
    except ValueError as e:
        return fail(str(e))
    if ours.scheduler != "local" and not ours.scheduler.startswith("tcp://"):
        return fail(f"--scheduler: '{ours.scheduler}' is not local or tcp://HOST:PORT")
    if ours.workers is not None and ours.workers < 0:
        return fail(f"--workers: {ours.workers} is negative")
    if ours.workers is not None and ours.scheduler != "local":
        return fail("--workers applies to --scheduler local only")
    out = settings["out"]
    rows_dir = os.path.join(out, "rows")
    try:
        os.makedirs(rows_dir, exist_ok=True)
    except OSError as e:
        return fail(f"cannot create {rows_dir}: {e.strerror}")

    from dask.distributed import Client, LocalCluster, as_completed
    workers = ours.workers if ours.workers is not None else settings["jobs"]
    if workers == 0:
        workers = os.cpu_count() or 1
    cluster = None
    if ours.scheduler == "local":
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=None)
        client = Client(cluster)
        where = f"a local cluster of {workers} workers"
    else:
        client = Client(ours.scheduler, timeout=30)
        workers = len(client.scheduler_info()["workers"])
        where = f"{ours.scheduler} ({workers} workers)"
    trials = settings["trials"]
    first = settings["first"]
    print(f"campaign: {trials} trials (first {first}, seed {settings['seed']}) on {where} -> {out}", flush=True)

    wall0 = time.monotonic()
    exit_codes = [0] * trials
    futures = {client.submit(task, rest, first + k, key=f"inhand-trial-{settings['seed']}-{first + k}",
                             pure=False): k for k in range(trials)}
    done = 0
    for future in as_completed(futures):
        k = futures[future]
        try:
            row = future.result()
            with open(os.path.join(rows_dir, f"{first + k}.csv"), "w") as f:
                f.write(row + "\n")
        except Exception as e:  # the trial's workers died (KilledWorker) or the row could not be written
            exit_codes[k] = -1
            print(f"campaign: trial {first + k}: {type(e).__name__}: {e}", file=sys.stderr, flush=True)
        done += 1
        if done % 10 == 0 or done == trials:
            print(f"  {done}/{trials} trials done", flush=True)
    wall = time.monotonic() - wall0
    client.close()
    if cluster is not None:
        cluster.close()

    command = "python3 -m inhand_sim.campaign " + " ".join(shlex.quote(a) for a in argv)
    return _core.report_campaign(rest, exit_codes, command, wall, workers)


if __name__ == "__main__":
    sys.exit(main())
