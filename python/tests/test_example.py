"""python/examples/closed_loop.py runs (briefly) and its Python loop equals the runner."""

import subprocess
import sys


def test_the_closed_loop_example_runs(root, tmp_path):
    script = root / "python" / "examples" / "closed_loop.py"
    out = subprocess.run(
        [sys.executable, str(script), "--duration", "8", "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=300,
    )
    assert out.returncode == 0, out.stderr
    assert "commands equal to simulate's: True" in out.stdout, out.stdout
