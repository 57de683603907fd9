"""The Python tutorial (examples/python/spring_grasp.py) runs, tracks the plan
and writes its plot."""
import os
import subprocess
import sys


def test_spring_grasp_tutorial(tmp_path):
    script = os.path.join(os.environ["INHAND_SOURCE_DIR"], "examples", "python", "spring_grasp.py")
    run = subprocess.run([sys.executable, script, str(tmp_path)], capture_output=True, text=True, timeout=600)
    print(run.stdout, run.stderr)
    assert run.returncode == 0
    assert "tracking RMS" in run.stdout
    assert os.path.getsize(tmp_path / "spring_grasp.png") > 10000
