"""A closed loop from Python, notebook style: EO-MPC1 on the Blue Endeavour inspection path.

    python python/examples/closed_loop.py [--duration S] [--current M_PER_S] [--out DIR]

1. the whole run in Rust (`eompc.simulate`, as `eompc simulate`), its log as numpy arrays;
2. the same loop driven from Python (`Controller.step` + `Plant.advance`), step by step, which
   gives the same commands bit for bit;
3. a figure of the path and the thruster power, if matplotlib is installed.
"""

import argparse
import pathlib
import time

import numpy as np

import eompc

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--duration", type=float, default=60.0, help="simulated time (s)")
parser.add_argument("--current", type=float, default=0.5, help="current toward +y (m/s)")
parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/python-example"))
args = parser.parse_args()

# %% 1. One run, entirely in Rust; the GIL is released while it goes.
run = eompc.simulate("eo-mpc1", duration=args.duration, current=args.current)
m = run["metrics"]
print(
    f"eo-mpc1, {m['current_mps']} m/s: {m['steps']} steps, position MAE {m['position_mae_m']:.3f} m, "
    f"energy {m['energy_wh']:.2f} Wh, solve median {m['solve_time_median_us']:.0f} µs"
)

# %% 2. The same loop from Python: measure, decide, hold the thrust for one control period.
trajectory = eompc.Trajectory.preset("blue-endeavour")
controller = eompc.Controller("eo-mpc1", trajectory=trajectory)
start = trajectory.sample(0.0)
start[6:] = 0.0  # at rest on the path's start
plant = eompc.Plant(eompc.Vehicle.from_toml("rexrov2"), current=args.current, state=start)
dt = controller.interval_s
steps = len(run["t"])
commands = np.empty((steps, 6))
started = time.perf_counter()
for k in range(steps):
    thrust, diagnostics = controller.step(plant.state, k * dt)
    commands[k] = thrust
    plant.advance(thrust, dt)
wall = time.perf_counter() - started
same = np.array_equal(commands, run["command"])
print(f"Python-driven loop: {wall / steps * 1e3:.2f} ms per step, commands equal to simulate's: {same}")
assert same, "the Python loop and the runner gave different commands"

# %% 3. A figure, if matplotlib is there.
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: no figure")
else:
    fig, (top, power) = plt.subplots(1, 2, figsize=(11, 4.5))
    top.plot(run["reference"][:, 0], run["reference"][:, 1], "k--", label="reference")
    top.plot(run["state"][:, 0], run["state"][:, 1], label="vehicle")
    top.set(xlabel="x (m)", ylabel="y (m)", title="from above, {I}")
    top.set_aspect("equal", adjustable="datalim")
    top.legend()
    power.plot(run["t"], run["total_power_w"])
    power.set(xlabel="t (s)", ylabel="thruster power (W)", title=f"{m['energy_wh']:.2f} Wh")
    args.out.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(args.out / "closed_loop.png", dpi=100)
    print(f"wrote {args.out / 'closed_loop.png'}")
