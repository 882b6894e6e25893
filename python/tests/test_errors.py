"""Bad input raises `eompc.Error` (a ValueError) naming the field, with the CLI's message."""

import pytest

import eompc


def cli_error(cli, *args):
    out = cli(*args, check=False)
    assert out.returncode == 2, out
    line = out.stderr.strip().splitlines()[0]
    assert line.startswith("eompc: error: "), line
    return line.removeprefix("eompc: error: ")


def test_an_override_out_of_range_names_the_field_as_the_cli(cli):
    expected = cli_error(cli, "simulate", "--controller", "eo-mpc1", "--set", "solver.tol=-1")
    with pytest.raises(eompc.Error) as e:
        eompc.simulate("eo-mpc1", overrides={"solver.tol": -1})
    assert str(e.value) == expected
    assert "solver.tol" in expected
    with pytest.raises(eompc.Error) as e:
        eompc.Controller("eo-mpc1", overrides={"solver.tol": -1})
    assert str(e.value) == expected


def test_an_unknown_field_is_named():
    with pytest.raises(ValueError, match="horizon.nonsense"):
        eompc.Controller("co-mpc1", overrides={"horizon.nonsense": 3})


def test_a_wrong_type_is_named():
    with pytest.raises(eompc.Error, match="solver.max_iter"):
        eompc.Controller("eo-mpc2", overrides={"solver.max_iter": "many"})


def test_a_bad_flag_value_is_the_cli_parser_s_refusal():
    with pytest.raises(eompc.Error, match="--duration.*must be positive"):
        eompc.simulate("eo-mpc1", duration=-1)
    with pytest.raises(eompc.Error, match="invalid value 'mpc9' for '--controller"):
        eompc.simulate("mpc9")
    with pytest.raises(eompc.Error, match="--current-direction"):
        eompc.simulate("eo-mpc1", current_direction=float("nan"))


def test_a_missing_vehicle_file_names_the_file_as_the_cli(cli, tmp_path):
    missing = tmp_path / "nope.toml"
    expected = cli_error(cli, "simulate", "--controller", "idle", "--vehicle", missing)
    with pytest.raises(eompc.Error) as e:
        eompc.simulate("idle", vehicle=missing)
    assert str(e.value) == expected
    with pytest.raises(eompc.Error) as e:
        eompc.Vehicle.from_toml(missing)
    assert str(e.value) == expected


def test_a_bad_vehicle_field_is_named(root, tmp_path):
    text = (root / "configs" / "vehicles" / "rexrov2.toml").read_text()
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("mass = ", "mass = -", 1))
    with pytest.raises(eompc.Error, match="mass"):
        eompc.Vehicle.from_toml(bad)


def test_arrays_of_the_wrong_length_are_named():
    model = eompc.Model(eompc.Vehicle.from_toml())
    with pytest.raises(ValueError, match="state must have 12 elements, got 3"):
        model.state_derivative([0, 0, 0], [0] * 6)
    with pytest.raises(ValueError, match=r"thrust \(N\) must have 6 elements"):
        model.rk4([0] * 12, [0] * 5, 0.2)
    with pytest.raises(ValueError, match="state must have 12"):
        eompc.Controller("eo-mpc1").step([0.0] * 11, 0.0)


def test_a_bad_plant_setting_is_named():
    with pytest.raises(eompc.Error, match="plant setting `step`"):
        eompc.Plant(eompc.Vehicle.from_toml(), step=0.0)


def test_a_case_without_a_field_names_it():
    with pytest.raises(eompc.Error, match="s_target"):
        eompc.solve_case({"variant": "EO-MPC1", "config": "default", "s_init": [0.0] * 12,
                          "f_prev": [0.0] * 6})


def test_neither_variant_nor_file():
    with pytest.raises(eompc.Error, match="neither a controller variant"):
        eompc.Controller("eo-mpc7")
