"""The Python binding's per-step overhead: a Python-driven closed loop (`Controller.step` +
`Plant.advance`, one call each per control period) against `eompc simulate` over the same run,
on the same machine, interleaved; and CasADi's bench (../shared/peers/casadi/bench.py) beside
`eompc bench solver` on its closed loop, when an interpreter with casadi is given.

    python python/bench/overhead.py [--duration 423] [--short-duration 40] [--repeats 7]
        [--casadi-python PY] [--casadi-steps 300] [--out docs/measurements/python]

Writes overhead.json in --out: the machine (lscpu's model name, cores), each figure's samples,
medians and least values (the figures use the least of the repeats: on a shared machine other
work only adds time). The goal (issue 13): overhead ≤ 5 % of a warm-started EO-MPC1 solve.
"""

import argparse
import json
import os
import pathlib
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import eompc

ROOT = pathlib.Path(__file__).resolve().parents[2]
CASADI = ROOT.parent / "shared" / "peers" / "casadi"


def machine():
    info = {}
    for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
        key, _, value = line.partition(":")
        if key.strip() in ("Model name", "CPU(s)", "Thread(s) per core", "Core(s) per socket"):
            info[key.strip()] = value.strip()
    return {
        "cpu": info.get("Model name", "unknown"),
        "cores": os.cpu_count(),
        "lscpu": info,
        "load_average": os.getloadavg(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "eompc": eompc.__version__,
        "commit": subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True,
                                 text=True).stdout.strip(),
    }


def cli_run(binary, duration):
    """`eompc simulate --controller eo-mpc1 --duration D --json`: wall time, metrics."""
    started = time.perf_counter()
    out = subprocess.run([binary, "simulate", "--controller", "eo-mpc1", "--duration",
                          str(duration), "--json"], capture_output=True, text=True, check=True)
    return time.perf_counter() - started, json.loads(out.stdout)


def python_loop(duration):
    """The closed loop driven from Python, as the runner drives it (no faults); the wall time
    includes the set-up (the trajectory, the controller, the plant), as the CLI's does."""
    started = time.perf_counter()
    trajectory = eompc.Trajectory.preset()
    controller = eompc.Controller("eo-mpc1", trajectory=trajectory)
    start = trajectory.sample(0.0)
    start[6:] = 0.0
    plant = eompc.Plant(eompc.Vehicle.from_toml(), state=start)
    dt = controller.interval_s
    steps = round(duration / dt)
    call_us, solve_us, commands = [], [], []
    for k in range(steps):
        before = time.perf_counter()
        thrust, d = controller.step(plant.state, k * dt)
        call_us.append((time.perf_counter() - before) * 1e6)
        solve_us.append(d["solve_time_us"])
        commands.append(thrust)
        plant.advance(thrust, dt)
    wall = time.perf_counter() - started
    return wall, np.array(call_us), np.array(solve_us), np.array(commands)


def casadi_bench(python, steps):
    """bench.py with EO-MPC1 on `steps` steps, and `eompc bench solver` on the same loop."""
    if python is None:
        return {"not_run": "no interpreter with casadi given (--casadi-python)"}
    python = os.path.abspath(python)  # bench.py runs in its own folder; a venv's link kept
    probe = subprocess.run([python, "-c", "import casadi; print(casadi.__version__)"],
                           capture_output=True, text=True)
    if probe.returncode != 0:
        return {"not_run": f"{python} cannot import casadi: {probe.stderr.strip()[-200:]}"}
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "casadi.json"
        subprocess.run([python, "bench.py", "--steps", str(steps), "--variants", "EO-MPC1",
                        "--json", str(out)], cwd=CASADI, check=True, capture_output=True,
                       env={**os.environ, "PYTHONPATH": str(CASADI)})
        result = json.loads(out.read_text())["results"][0]
    return {"casadi": probe.stdout.strip(), "steps": steps, "median_ms": result["t_med_ms"],
            "p90_ms": result["t_p90_ms"], "iterations_median": result["it_med"],
            "command": f"python bench.py --steps {steps} --variants EO-MPC1"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=423.0, help="simulated time (s)")
    ap.add_argument("--short-duration", type=float, default=40.0, help="the short run (s)")
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--binary", default=str(ROOT / "target" / "release" / "eompc"))
    ap.add_argument("--casadi-python", default=None)
    ap.add_argument("--casadi-steps", type=int, default=300)
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "docs" / "measurements" / "python")
    args = ap.parse_args()

    # Each kind of run at a short and at the full duration, interleaved so that a change of
    # load hits all alike; the difference of the two is the per-step cost without the fixed
    # ones (process start, the metrics' path geometry, which the Python loop does not compute).
    durations = {"short": args.short_duration, "full": args.duration}
    samples = {f"{kind}_{d}": [] for kind in ("cli", "python_simulate", "python_loop")
               for d in durations}
    calls, solves, steps = [], [], {}
    for _ in range(args.repeats):
        for d, duration in durations.items():
            wall, metrics = cli_run(args.binary, duration)
            samples[f"cli_{d}"].append(wall)
            steps[d] = metrics["steps"]
            started = time.perf_counter()
            run = eompc.simulate("eo-mpc1", duration=duration)
            samples[f"python_simulate_{d}"].append(time.perf_counter() - started)
            wall, call_us, solve_us, commands = python_loop(duration)
            samples[f"python_loop_{d}"].append(wall)
            assert np.array_equal(commands, run["command"]), "the Python loop left the runner's run"
            if d == "full":
                calls.append(call_us)
                solves.append(solve_us)
    median = {k: statistics.median(v) for k, v in samples.items()}
    # The least of the repeats: the machine is shared, and other work only ever adds time.
    least = {k: min(v) for k, v in samples.items()}
    extra_steps = steps["full"] - steps["short"]
    slope_us = {kind: (least[f"{kind}_full"] - least[f"{kind}_short"]) / extra_steps * 1e6
                for kind in ("cli", "python_simulate", "python_loop")}
    solve_median_us = float(np.median(np.concatenate(solves)))
    end_to_end_us = (least["python_loop_full"] - least["cli_full"]) / steps["full"] * 1e6
    per_step_us = slope_us["python_loop"] - slope_us["cli"]
    # What one Controller.step costs beyond its solve: the crossing, the arrays, the dict, and
    # the Rust step's own work outside the solver (sampling the reference): an upper bound.
    call_overhead_us = float(np.median(np.concatenate(calls) - np.concatenate(solves)))
    result = {
        "what": "EO-MPC1 on the Blue Endeavour preset at 0 m/s: a Python loop of Controller.step "
                "and Plant.advance against `eompc simulate` (same run: commands bit-identical)",
        "machine": machine(),
        "commands": {
            "cli": "eompc simulate --controller eo-mpc1 --duration D --json",
            "python_simulate": "eompc.simulate('eo-mpc1', duration=D)",
            "python_loop": "python/bench/overhead.py: python_loop(D)",
            "this": "python python/bench/overhead.py " + " ".join(sys.argv[1:]),
        },
        "durations_s": durations,
        "steps": steps,
        "repeats": args.repeats,
        "samples_s": samples,
        "median_s": median,
        "least_s": least,
        "per_step_us": slope_us,
        "solve_time_median_us": solve_median_us,
        "cli_solve_time_median_us": metrics["solve_time_median_us"],
        "end_to_end_difference_per_step_us": end_to_end_us,
        "per_step_overhead_us": per_step_us,
        "per_step_overhead_of_solve": per_step_us / solve_median_us,
        "step_call_beyond_solve_us": call_overhead_us,
        "step_call_beyond_solve_of_solve": call_overhead_us / solve_median_us,
        "goal_of_solve": 0.05,
        "goal_met": max(per_step_us, call_overhead_us) / solve_median_us <= 0.05,
    }
    casadi = casadi_bench(args.casadi_python, args.casadi_steps)
    if "median_ms" in casadi:
        bench = subprocess.run([args.binary, "bench", "solver", "--variant", "EO-MPC1", "--steps",
                                str(args.casadi_steps), "--json"], capture_output=True,
                               text=True, check=True)
        ours = json.loads(bench.stdout)[0]
        casadi["eompc_bench_solver_median_us"] = ours["median_us"]
        casadi["ratio"] = casadi["median_ms"] * 1e3 / ours["median_us"]
        casadi["eompc_command"] = f"eompc bench solver --steps {args.casadi_steps} --json"
    result["casadi_bench"] = casadi
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / "overhead.json"
    path.write_text(json.dumps(result, indent=1) + "\n")
    keys = ["least_s", "per_step_us", "solve_time_median_us", "end_to_end_difference_per_step_us",
            "per_step_overhead_us", "step_call_beyond_solve_us", "goal_met"]
    print(json.dumps({k: result[k] for k in keys}, indent=1))
    print("casadi:", json.dumps(casadi))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
