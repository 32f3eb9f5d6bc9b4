"""abreast.simulate: the time series of a scenario (dict, text or file) are those of the
NetCDF file `abreast simulate` writes for it, under the same names; and the pendulum keeps
its length and its energy as the SPOOK stepper promises."""

import numpy as np
import pytest
import xarray
import yaml

import abreast

# The same code and input in another process: the stepper is serial, so the numbers are
# bit-identical; 1e-12 of each variable's largest magnitude allows for a differently
# compiled libm call (the CLI and the module are two link units) and nothing else.
ROUND_OFF = 1e-12


@pytest.fixture(scope="module")
def scenario(source_dir):
    d = yaml.safe_load((source_dir / "examples" / "loading_arm.yaml").read_text())
    d["simulation"]["duration"] = 0.5  # of 4 s: 500 steps of 1 ms
    return d


@pytest.fixture(scope="module")
def cli_run(scenario, cli, tmp_path_factory):
    folder = tmp_path_factory.mktemp("simulate")
    path = folder / "arm.yaml"
    path.write_text(abreast.yaml_text(scenario))
    run = cli("simulate", path, "-o", folder / "arm.nc", "--quiet")
    assert run.returncode == 0, run.stderr
    with xarray.open_dataset(folder / "arm.nc") as ds:
        return path, ds.load()


def test_time_series_are_the_cli_netcdf(scenario, cli_run, comparable_attrs):
    path, ref = cli_run
    ds = abreast.simulate(scenario)
    assert set(ds.variables) == set(ref.variables)
    assert set(ds.dims.items()) == set(ref.dims.items())
    for name, v in ref.variables.items():
        assert ds[name].dims == v.dims and ds[name].attrs == v.attrs, name
        if v.dtype.kind == "f":
            np.testing.assert_allclose(ds[name].values, v.values, rtol=0, atol=ROUND_OFF * max(np.nanmax(np.abs(v.values)), 1e-300),
                                       err_msg=name)
        else:
            np.testing.assert_array_equal(ds[name].values, v.values, err_msg=name)
    # Only the scenario's name and the run's timings differ.
    assert set(ds.attrs) == set(ref.attrs)
    assert comparable_attrs(ds.attrs, "scenario") == comparable_attrs(ref.attrs, "scenario")
    assert ds.attrs["scenario"] == "<dict>" and ref.attrs["scenario"] == str(path)
    assert ds.sizes["time"] == 51  # 0 ... 0.5 s every 0.01 s
    assert ds["joint"].values.tolist() == ["slew", "inboard_hinge", "outboard_hinge", "coupler"]
    from_file = abreast.simulate(path)
    assert comparable_attrs(from_file.attrs, "") == comparable_attrs(ref.attrs, "")
    np.testing.assert_array_equal(from_file["position"].values, ds["position"].values)


def test_pendulum_keeps_its_length_and_energy():
    # examples/pendulum.yaml: a 1 m rod on a hinge at the origin, released at 60°.
    scenario = {
        "simulation": {"duration": 2.0, "time_step": 0.001, "output_step": 0.01, "gravity": [0, 0, -9.81]},
        "bodies": [{"name": "rod", "mass": 2.0, "inertia": [0.1667, 0.1667, 0.001],
                    "position": [-0.4330127, 0.0, -0.25], "euler_deg": [0, 60, 0]}],
        "joints": [{"name": "pivot", "type": "hinge", "body1": "ground", "body2": "rod",
                    "point": [0.0, 0.0, 0.0], "axis": [0, 1, 0]}],
    }
    ds = abreast.simulate(scenario)
    r = np.linalg.norm(ds["position"].sel(body="rod").values, axis=1)
    # The COG keeps its distance from the pivot (0.5 m to the 7 digits of the initial
    # position) to within the constraint violation SPOOK records (docs/multibody.md).
    assert abs(r[0] - 0.5) < 1e-8
    assert np.abs(r - r[0]).max() <= ds["constraint_violation"].values.max() + 1e-12
    e = ds["kinetic_energy"].values + ds["potential_energy"].values
    # SPOOK dissipates a little energy at 1 ms steps; 1 % of the swing's energy over 2 s bounds it.
    swing = 2.0 * 9.81 * 0.5 * (1 - np.cos(np.radians(60)))
    assert np.abs(e - e[0]).max() <= 0.01 * swing


def test_bad_scenario(scenario):
    d = dict(scenario)
    d["joints"] = [dict(scenario["joints"][0], body2="nobody")]
    with pytest.raises(abreast.InputError, match=r"^<dict>:\d+: .*'nobody'"):
        abreast.simulate(d)
