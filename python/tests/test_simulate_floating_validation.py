"""abreast.simulate on a floating barge (issue 11): the Dataset holds the floating-body
variables of the NetCDF file `abreast simulate` writes for the same scenario, under the same
names, dims and coordinates (motion (time, body, dof) with dof = Surge ... Yaw, the force
components, wave_elevation (time, point), added_mass_infinite, retardation_kernel
(kernel_time, radiating_dof, influenced_dof), the element budget, the set-up attributes), and
they mean what the docs say. The barge of tests/timedomain/data/td_barge.yaml, whose
database the ctest fixture `timedomain_databases` writes (python/python.cmake makes this
file require it), in a regular wave (a = 1 cm, omega = 6 rad/s, heading 45 deg, 0.5 s ramp),
convolution radiation, 1.5 s of 10 ms steps."""

import math
import os
import pathlib

import numpy as np
import pytest
import xarray

import abreast

# The same code and input in another process: the set-up and the stepper are serial, so the
# numbers are bit-identical (measured: 0 difference); 1e-12 of each variable's largest
# magnitude allows for a differently compiled libm call (the CLI and the module are two
# link units) and nothing else, as test_simulate.py.
ROUND_OFF = 1e-12

AMPLITUDE, OMEGA, HEADING_DEG, RAMP, G = 0.01, 6.0, 45.0, 0.5, 9.81
GAUGES = [[0.0, 0.0], [0.5, 1.0]]
DIAG = lambda d: [[d[i] if i == j else 0.0 for j in range(6)] for i in range(6)]  # noqa: E731


@pytest.fixture(scope="module")
def scenario():
    database = pathlib.Path(os.environ["ABREAST_BUILD_DIR"]) / "timedomain_databases" / "td_barge.nc"
    assert database.exists(), f"{database}: run through ctest (the fixture timedomain_databases writes it)"
    return {
        "simulation": {"duration": 1.5, "time_step": 0.01, "output_step": 0.05},
        "hydrodynamics": {"database": str(database), "radiation": "convolution"},
        "bodies": [{"name": "barge", "hydrodynamic_body": "barge",
                    "viscous_damping": {"linear": DIAG([150, 150, 0, 10, 0, 70])}}],
        "forces": [{"type": "linear", "name": "mooring", "bodies": ["barge"], "stiffness": DIAG([150, 150, 0, 0, 0, 75])}],
        "waves": {"type": "regular", "amplitude": AMPLITUDE, "omega": OMEGA, "heading_deg": HEADING_DEG, "ramp": RAMP},
        "output_points": GAUGES,
    }


@pytest.fixture(scope="module")
def runs(scenario, cli, tmp_path_factory):
    folder = tmp_path_factory.mktemp("floating")
    path = folder / "barge.yaml"
    path.write_text(abreast.yaml_text(scenario))
    run = cli("simulate", path, "-o", folder / "barge.nc", "--quiet")
    assert run.returncode == 0, run.stderr
    with xarray.open_dataset(folder / "barge.nc") as ref:
        ref = ref.load()
    return abreast.simulate(scenario, quiet=True), ref


def test_dataset_is_the_cli_netcdf(runs, comparable_attrs):
    ds, ref = runs
    assert set(ds.variables) == set(ref.variables)
    assert set(ds.dims.items()) == set(ref.dims.items())
    for name, v in ref.variables.items():
        assert ds[name].dims == v.dims and ds[name].attrs == v.attrs, name
        if v.dtype.kind == "f":
            np.testing.assert_allclose(ds[name].values, v.values, rtol=0,
                                       atol=ROUND_OFF * max(np.nanmax(np.abs(v.values), initial=0.0), 1e-300), err_msg=name)
        else:
            np.testing.assert_array_equal(ds[name].values, v.values, err_msg=name)
    assert set(ds.attrs) == set(ref.attrs)
    assert comparable_attrs(ds.attrs, "scenario") == comparable_attrs(ref.attrs, "scenario")


def test_floating_variables_have_the_documented_names_and_dims(runs):
    ds, _ = runs
    assert ds["dof"].values.tolist() == ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    for name in ("motion", "excitation_force", "radiation_force", "hydrostatic_force", "drift_force", "viscous_force"):
        assert ds[name].dims == ("time", "body", "dof"), name
    assert ds["wave_elevation"].dims == ("time", "point")
    assert ds["added_mass_infinite"].dims == ("radiating_dof", "influenced_dof")
    assert ds["retardation_kernel"].dims == ("kernel_time", "radiating_dof", "influenced_dof")
    dofs = [f"barge__{d}" for d in ds["dof"].values]
    assert ds["influenced_dof"].values.tolist() == dofs and ds["radiating_dof"].values.tolist() == dofs
    # K sampled at the engine's step from 0 over the memory window the attributes state.
    kt = ds["kernel_time"].values
    assert kt[0] == 0.0 and kt[1] == pytest.approx(0.01, rel=1e-12)
    assert kt[-1] == pytest.approx(ds.attrs["kernel_memory_s"], rel=1e-12)
    assert ds.attrs["added_mass_infinite_source"] in ("bem", "ogilvie")
    # The scenario's spring, then the elements the set-up added (their budget is in element_*).
    elements = ds["force_element"].values.tolist()
    assert elements[0] == "mooring"
    assert {"hydrostatics", "radiation", "viscous_damping", "wave_excitation"} <= set(elements)
    assert ds["element_power_non_conservative"].dims == ("time", "force_element")
    assert ds.sizes["time"] == 31  # 0 ... 1.5 s every 0.05 s


def test_motion_gauges_and_forces_mean_what_the_docs_say(runs):
    ds, _ = runs
    barge = dict(body="barge")
    # motion's translation is the COG's displacement from t = 0 (the same subtraction: exact).
    position = ds["position"].sel(**barge).values
    np.testing.assert_array_equal(ds["motion"].sel(**barge).values[:, :3], position - position[0])
    assert np.all(ds["motion"].sel(**barge).values[0] == 0.0)
    # The gauges' incident elevation r(t) a cos(omega t - k (x cos b + y sin b)), k = omega²/g
    # (deep water), r = (1 - cos(pi t / T)) / 2 during the ramp: 1e-15 m, round-off of cos at
    # arguments below 20 rad times a = 0.01 m (measured 1.7e-18 m in test_api_floating).
    t = ds["time"].values
    ramp = np.where(t >= RAMP, 1.0, 0.5 * (1 - np.cos(np.pi * t / RAMP)))
    k, b = OMEGA**2 / G, math.radians(HEADING_DEG)
    for p, (x, y) in enumerate(GAUGES):
        assert ds["point_x"].values[p] == x and ds["point_y"].values[p] == y
        expected = ramp * AMPLITUDE * np.cos(OMEGA * t - k * (x * math.cos(b) + y * math.sin(b)))
        np.testing.assert_allclose(ds["wave_elevation"].values[:, p], expected, rtol=0, atol=1e-15)
    # At rest: the hydrostatic heave force is the buoyancy m g = rho g L B T of the 2.47 x 0.6 x
    # 0.1 m box (1e-12 relative: the mesh volume is exact to round-off), no excitation (r(0) = 0).
    mg = 1000.0 * G * 2.47 * 0.6 * 0.1
    assert ds["hydrostatic_force"].sel(**barge, dof="Heave").values[0] == pytest.approx(mg, rel=1e-12)
    assert np.all(ds["excitation_force"].sel(**barge).values[0] == 0.0)
    # The budget's sums are the sums over the elements (summation order only).
    for part in ("conservative", "non_conservative"):
        per = ds[f"element_power_{part}"].values
        np.testing.assert_allclose(ds[f"power_{part}"].values, per.sum(axis=1), rtol=0,
                                   atol=1e-12 * max(np.abs(per).max(), 1e-300))


def test_no_floating_variables_without_water():
    ds = abreast.simulate({
        "simulation": {"duration": 0.05, "time_step": 0.001, "output_step": 0.01},
        "bodies": [{"name": "rod", "mass": 2.0, "inertia": [0.1667, 0.1667, 0.001], "position": [0.0, 0.0, -0.5]}],
        "joints": [{"name": "pivot", "type": "spherical", "body1": "ground", "body2": "rod", "point": [0.0, 0.0, 0.0]}],
    })
    for name in ("motion", "excitation_force", "wave_elevation", "retardation_kernel", "added_mass_infinite"):
        assert name not in ds.variables, name
    assert "dof" not in ds.dims and "kernel_time" not in ds.dims
    assert "added_mass_infinite_source" not in ds.attrs
    assert "power_non_conservative" in ds.variables  # the budget is always there
