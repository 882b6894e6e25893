"""The parts compose into the closed loop: a Python loop of `Controller.step` and
`Plant.advance` reproduces `simulate`'s run bit for bit (the runner does the same with no
faults: measure, decide, hold the command for one period)."""

import threading
import time

import numpy as np

import eompc


def python_loop(controller, trajectory, steps, current=0.0):
    start = trajectory.sample(0.0)
    start[6:] = 0.0  # at rest, with the reference's pose
    plant = eompc.Plant(eompc.Vehicle.from_toml(), current=current, state=start)
    dt = controller.interval_s
    commands = []
    for k in range(steps):
        thrust, diagnostics = controller.step(plant.state, k * dt)
        assert diagnostics["source"] == "solution", diagnostics
        commands.append(thrust)
        plant.advance(thrust, dt)
    return np.array(commands), plant


def test_python_loop_is_the_runner():
    run = eompc.simulate("eo-mpc1", duration=6, current=0.5)
    controller = eompc.Controller("eo-mpc1")
    commands, plant = python_loop(controller, eompc.Trajectory.preset(), 30, current=0.5)
    np.testing.assert_array_equal(commands, run["command"])
    np.testing.assert_array_equal(plant.state, run["end"]["state"])
    assert plant.energy_wh == run["end"]["energy_wh"]


def test_the_gil_is_released_during_a_run():
    ticks = 0
    done = threading.Event()

    def run():
        eompc.simulate("eo-mpc1", duration=10)
        done.set()

    worker = threading.Thread(target=run)
    started = time.perf_counter()
    worker.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0)
    worker.join()
    # With the GIL held for the whole run this thread could not count at all meanwhile.
    assert time.perf_counter() - started > 0.05
    assert ticks > 100, ticks
