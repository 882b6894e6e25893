"""The binding's results equal the CLI's for the same run, bit for bit: a closed loop's metrics,
a solved case, a plan. Only wall-clock figures (solve times) may differ."""

import json

import numpy as np
import pytest

import eompc

# Wall-clock figures: they cannot repeat between two executions.
WALL_CLOCK = {"solve_time_median_us", "solve_time_p99_us", "solve_time_max_us", "solve_time_us",
              "solve_time_s"}


def without_wall_clock(d):
    return {k: v for k, v in d.items() if k not in WALL_CLOCK}


@pytest.mark.parametrize(
    "flags, kwargs",
    [
        (["--controller", "eo-mpc1", "--duration", "20"], dict(controller="eo-mpc1", duration=20)),
        (
            ["--controller", "co-mpc1", "--duration", "10", "--current", "0.5", "--current-direction", "45"],
            dict(controller="co-mpc1", duration=10, current=0.5, current_direction=45),
        ),
        (
            ["--controller", "eo-mpc3", "--duration", "6", "--set", "solver.hessian=gauss-newton"],
            dict(controller="eo-mpc3", duration=6, overrides={"solver.hessian": "gauss-newton"}),
        ),
        (["--controller", "idle", "--duration", "5"], dict(controller="idle", duration=5)),
    ],
)
def test_simulate_metrics_equal_the_cli(cli_json, flags, kwargs):
    expected = cli_json("simulate", *flags)
    got = eompc.simulate(**kwargs)["metrics"]
    assert without_wall_clock(got) == without_wall_clock(expected)


def test_simulate_out_writes_the_cli_folder(cli, tmp_path):
    cli("simulate", "--controller", "eo-mpc1", "--duration", "4", "--out", tmp_path / "cli")
    eompc.simulate("eo-mpc1", duration=4, out=tmp_path / "py")
    for name in ["log.csv", "run.toml", "controller.toml"]:
        a = (tmp_path / "cli" / name).read_text().splitlines()
        b = (tmp_path / "py" / name).read_text().splitlines()
        if name == "log.csv":  # the solve-time column is wall clock
            col = a[0].split(",").index("solve_time_us")
            a = [",".join(v for i, v in enumerate(r.split(",")) if i != col) for r in a]
            b = [",".join(v for i, v in enumerate(r.split(",")) if i != col) for r in b]
        assert a == b, name


def test_the_log_arrays_are_the_log(tmp_path):
    run = eompc.simulate("eo-mpc1", duration=4, out=tmp_path)
    header, *rows = (tmp_path / "log.csv").read_text().splitlines()
    names = header.split(",")
    table = [dict(zip(names, r.split(","))) for r in rows]
    steps = len(run["t"])
    assert steps == run["metrics"]["steps"] == 20
    assert run["state"].shape == (steps, 12) and run["command"].shape == (steps, 6)
    for k in range(steps):
        assert float(table[k]["t"]) == run["t"][k]
        assert float(table[k]["x"]) == run["state"][k, 0]
        assert float(table[k]["energy_wh"]) == run["energy_wh"][k]
    np.testing.assert_array_equal(run["end"]["state"], run["metrics"]["final_state"])


def test_solve_case_equals_eompc_solve(cli_json, root, tmp_path):
    fixture = json.loads((root / "fixtures" / "ipopt-reference.json").read_text())["cases"][0]
    case = {k: fixture[k] for k in ["s_init", "s_target", "f_prev"]}
    case.update(variant="EO-MPC1", config="default")
    path = tmp_path / "case.json"
    path.write_text(json.dumps(case))
    expected = cli_json("solve", "--case", path)
    got = eompc.solve_case(case)
    assert got["status"] == expected["status"] == "solved"
    assert got["objective"] == expected["objective"]
    assert got["iterations"] == expected["iterations"]
    np.testing.assert_array_equal(got["U"], np.array(expected["U"]))
    np.testing.assert_array_equal(got["X"], np.array(expected["X"]))
    # Against IPOPT's fixture: the same optimum (its objective to 1e-6 relative).
    ipopt = fixture["results"]["EO-MPC1"]["default"]["objective"]
    assert got["objective"] == pytest.approx(ipopt, rel=1e-6)
    many = eompc.solve_case([case, {k: np.asarray(v) if isinstance(v, list) else v
                                    for k, v in case.items()}])
    assert [m["objective"] for m in many] == [got["objective"]] * 2


def waypoint_file(path, points, speed=0.28):
    """A UUV Simulator waypoint file through `points` (m, {I}) at `speed` (m/s)."""
    rows = [f"- point: {list(map(float, p))}\n  max_forward_speed: {speed}" for p in points]
    path.write_text("\n".join(["inertial_frame_id: world", "waypoints:", *rows]) + "\n")
    return path


def test_plan_equals_eompc_plan(cli_json, tmp_path):
    # An L of 6 m then 4 m at 5 m depth, on a 0.5 s grid: a plan in a second.
    path = waypoint_file(tmp_path / "l.yaml", [(0, 0, -5), (6, 0, -5), (6, 4, -5)])
    expected = cli_json("plan", "--waypoints", path, "--set", "grid.stage_s=0.5")
    got = eompc.plan(waypoints=path, overrides={"grid.stage_s": 0.5})
    arrays = {"t", "s", "state", "thrust", "power_w"}
    summary = {k: v for k, v in got.items() if k not in arrays}
    assert without_wall_clock(summary) == without_wall_clock(expected)
    n = expected["stages"] + 1
    assert got["state"].shape == (n, 12) and got["thrust"].shape[1] == 6
    assert got["t"][-1] == pytest.approx(expected["duration_s"])
