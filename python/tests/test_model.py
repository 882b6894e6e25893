"""The model, the plant and the trajectories from Python, against independent references:
finite differences of the interval, the physics of a buoyant vehicle, the reference's own
start."""

import numpy as np
import pytest

import eompc


@pytest.fixture(scope="module")
def vehicle():
    return eompc.Vehicle.from_toml("rexrov2")


def test_vehicle_preset(vehicle, root):
    assert vehicle.name == "RexROV 2"
    assert vehicle.max_thrust_n > 0
    from_file = eompc.Vehicle.from_toml(root / "configs" / "vehicles" / "rexrov2.toml")
    assert from_file.params == vehicle.params


def test_interval_jacobian_matches_finite_differences(vehicle):
    model = eompc.Model(vehicle)
    rng = np.random.default_rng(7)
    x = np.concatenate([[30.0, 2.0, -5.0], rng.normal(0, 0.1, 3), rng.normal(0, 0.2, 6)])
    u = rng.uniform(-300, 300, 6)
    x_next, a, b = model.interval_jacobian(x, u, 0.2)
    np.testing.assert_array_equal(x_next, model.rk4(x, u, 0.2))
    h = 1e-6
    for j in range(12):
        e = np.zeros(12)
        e[j] = h
        fd = (model.rk4(x + e, u, 0.2) - model.rk4(x - e, u, 0.2)) / (2 * h)
        np.testing.assert_allclose(a[:, j], fd, rtol=1e-5, atol=1e-7)
    for j in range(6):
        e = np.zeros(6)
        e[j] = 1e-3
        fd = (model.rk4(x, u + e, 0.2) - model.rk4(x, u - e, 0.2)) / 2e-3
        np.testing.assert_allclose(b[:, j], fd, rtol=1e-5, atol=1e-10)


def test_state_derivative_is_the_buoyant_rise(vehicle):
    # At rest, level and no thrust, the controllers' model (diagonal added mass): only the net
    # buoyancy B - W acts, along z (up), against the mass plus its added mass in heave.
    p = vehicle.params
    model = eompc.Model(vehicle)
    rest = np.zeros(12)
    rest[2] = -5.0
    d = model.state_derivative(rest, np.zeros(6))
    net = p["hydrostatics"]["buoyancy"] - p["hydrostatics"]["weight"]
    heave_mass = p["rigid_body"]["mass"] + p["hydrodynamics"]["added_mass"][2][2]
    assert d[8] == pytest.approx(net / heave_mass, rel=1e-12)
    np.testing.assert_array_equal(np.delete(d, 8), np.zeros(11))


def test_plant_floats_up_without_thrust(vehicle):
    plant = eompc.Plant(vehicle)
    z0 = plant.state[2]
    flags = plant.advance(np.zeros(6), 5.0)
    assert plant.time == pytest.approx(5.0)
    assert plant.state[2] > z0 + 0.1
    assert plant.energy_wh == 0.0
    assert flags == {"saturated": [False] * 6, "non_finite": [False] * 6}
    flags = plant.step([1e4, 0, 0, 0, 0, 0])
    assert flags["saturated"][0]


def test_trajectory_samples(root):
    t = eompc.Trajectory.preset()
    assert t.duration == pytest.approx(423.07, abs=0.01)
    one = t.sample(10.0)
    many = t.sample(np.array([0.0, 10.0]))
    assert one.shape == (12,) and many.shape == (2, 12)
    np.testing.assert_array_equal(many[1], one)
    run = eompc.simulate("idle", duration=2, trajectory=t)
    np.testing.assert_array_equal(run["reference"][0], t.sample(0.0))
    assert "blue-endeavour" in eompc.Trajectory.presets()


def test_controller_step_gives_a_command_and_diagnostics():
    c = eompc.Controller("eo-mpc1", overrides={"solver.tol": 1e-6, "solver.max_iter": np.int64(50)})
    assert c.variant == "eo-mpc1" and c.interval_s == pytest.approx(0.2)
    assert c.config["solver"]["tol"] == 1e-6 and c.config["solver"]["max_iter"] == 50
    state = eompc.Trajectory.preset().sample(0.0)
    state[6:] = 0
    thrust, d = c.step(state, 0.0)
    assert thrust.shape == (6,) and np.all(np.abs(thrust) <= 800)
    assert d["status"] == "solved" and d["iterations"] > 0 and d["solve_time_us"] > 0
    assert d["target"].shape == (12,)


def test_controller_from_a_configuration_file(tmp_path):
    # simulate --out writes every field of the configuration used as controller.toml.
    eompc.simulate("eo-mpc2", duration=1, out=tmp_path, overrides={"solver.tol": 1e-7})
    c = eompc.Controller(tmp_path / "controller.toml")
    assert c.variant == "eo-mpc2"
    assert c.config == eompc.Controller("eo-mpc2", overrides={"solver.tol": 1e-7}).config
