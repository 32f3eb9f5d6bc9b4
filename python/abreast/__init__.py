"""abreast: hydrodynamics of ships side by side, from Python.

The C++ library through its extension module ``_abreast`` (meshes, hydrostatics, spectra,
statistics, case parsing), plus this pure-Python layer: case input as a file, YAML text or
dict; results as ``xarray.Dataset`` in the layout of the NetCDF files of ``abreast solve``
and ``abreast simulate`` (Capytaine's layout for the frequency domain); the statistics table
of ``abreast stats``. See docs/python.md for the API, units and an example session.

Conventions as the CLI's: SI units, z up, z = 0 the mean free surface, heading = direction
the waves travel (radians in results, ``*_deg`` keys in case files), time convention
Re{X exp(-i omega t)}, DOF order surge, sway, heave, roll, pitch, yaw, DOF names
``BODY__Surge``.

Errors: bad input raises :class:`InputError` (a ``ValueError``) whose ``str()`` is the
message the CLI prints after ``abreast: error: ``, e.g.
``"<dict>:7: unknown key 'drat' in bodies[0].mesh.box (expected one of: ...)"``.
"""

import math
import os
import tempfile
import warnings as _warnings

from . import _abreast
from ._abreast import (  # noqa: F401  (re-exported API)
    Hydrostatics,
    InputError,
    Mesh,
    Spectrum,
    box,
    bretschneider_spectrum,
    cylinder,
    hydrostatics,
    ittc2_spectrum,
    ittc_spectrum,
    jonswap_spectrum,
    merge,
    pierson_moskowitz_spectrum,
    read_mesh,
    response_moments,
    response_statistics,
    sphere,
    tabulated_spectrum,
    wave_number,
    wigley,
    write_mesh,
)

__version__ = _abreast.__version__

__all__ = [
    "AbreastWarning", "Hydrostatics", "InputError", "Mesh", "Spectrum", "box", "bretschneider_spectrum",
    "check_case", "check_scenario", "cylinder", "hydrostatics", "ittc2_spectrum", "ittc_spectrum",
    "jonswap_spectrum", "merge", "merge_complex_values", "pierson_moskowitz_spectrum", "read_mesh",
    "read_results", "response_moments", "response_statistics", "simulate", "solve", "spectrum", "sphere", "stats",
    "tabulated_spectrum", "wave_number", "wigley", "write_mesh", "yaml_text",
]


class AbreastWarning(UserWarning):
    """A physics or mesh warning of a run (the lines the CLI prints as ``abreast: warning: ...``)."""


def _input_error(where, what, expected=""):
    """An InputError composed as the C++ one (core/error.hpp: 'where: what (expected ...)')."""
    message = f"{where}: {what}" if where else what
    if expected:
        message += f" (expected {expected})"
    e = InputError(message)
    e.where, e.problem, e.expected = where, what, expected
    return e


# ---- case input ------------------------------------------------------------------------

def yaml_text(case, source="<dict>"):
    """The YAML text a case or scenario dict is parsed as (conversion rules: python/src/cases.cpp)."""
    return _abreast._yaml_text(case, source)


def _case_input(case, text, source):
    """(kind, value, source): ('file', path, path) or ('text', yaml, name) from the ways a
    case can be given: a dict, a path (str without a newline or os.PathLike) or YAML text
    (text=..., or a str with a newline)."""
    if text is not None:
        if case is not None:
            raise TypeError("give the case either positionally or as text=, not both")
        return "text", text, source or "<text>"
    if isinstance(case, dict):
        name = source or "<dict>"
        return "text", _abreast._yaml_text(case, name), name
    if isinstance(case, os.PathLike):
        return "file", os.fspath(case), os.fspath(case)
    if isinstance(case, str):
        if "\n" in case:
            return "text", case, source or "<text>"
        return "file", case, case
    raise TypeError(f"a case is a dict, a path or YAML text, not {type(case).__name__}")


def check_case(case=None, *, text=None, source=None):
    """Parse a frequency-domain case (dict, path or YAML text) without solving it, with the
    CLI's parser and messages; returns bodies, omega (rad/s), wave_direction (rad), rho,
    g, water_depth (m, inf for deep water). `source` names dict/text input in messages and
    is the folder relative mesh files are found from (default '<dict>'/'<text>': the
    current folder)."""
    kind, value, name = _case_input(case, text, source)
    if kind == "file":
        return _abreast._check_case_file(value)
    return _abreast._check_case(value, name)


def check_scenario(scenario=None, *, text=None, source=None):
    """Parse a multibody scenario (dict, path or YAML text) without running it; returns
    bodies, joints, duration, time_step, output_step (s)."""
    kind, value, name = _case_input(scenario, text, source)
    if kind == "file":
        return _abreast._check_scenario_file(value)
    return _abreast._check_scenario(value, name)


# ---- results as xarray -----------------------------------------------------------------

def _open_netcdf(path):
    """The whole file as an in-memory xarray.Dataset (the file is closed on return)."""
    import xarray

    with xarray.open_dataset(path) as ds:
        return ds.load()


def _dataset_via_netcdf(write):
    """Call write(path) on a temporary NetCDF file, load it with xarray, delete it."""
    with tempfile.TemporaryDirectory(prefix="abreast-") as d:
        path = os.path.join(d, "results.nc")
        write(path)
        return _open_netcdf(path)


def read_results(path):
    """A results file of ``abreast solve`` (or Capytaine's layout) as an in-memory
    xarray.Dataset, checked as ``abreast stats`` reads it (InputError naming the file and
    the missing variable)."""
    path = os.fspath(path)
    _abreast._check_results(path)
    return _open_netcdf(path)


def _warn(lines, quiet):
    # stacklevel: _warn <- write <- _dataset_via_netcdf <- solve/simulate <- the caller.
    if not quiet:
        for line in lines:
            _warnings.warn(line, AbreastWarning, stacklevel=5)


def solve(case=None, *, text=None, source=None, quiet=False, progress=None, use_symmetry=True,
          max_wall_time=math.inf):
    """Run the frequency-domain study of a case, as ``abreast solve``, and return its results
    as an in-memory xarray.Dataset in the layout of the NetCDF file the CLI writes
    (Capytaine's: dims omega, wave_direction, radiating_dof, influenced_dof, complex = [re,
    im], body, point...; the same variables, coordinates and attributes, see
    docs/interfaces.md). The case is a dict, a path, or YAML text (``text=``, or a str with
    a newline); `source` names dict/text input in messages and attributes and is the folder
    relative mesh files are found from (default '<dict>' / '<text>': the current folder).
    Warnings are issued as :class:`AbreastWarning` unless quiet; `progress(done, total,
    detail)` is called after each frequency; Ctrl-C stops the run with KeyboardInterrupt.
    use_symmetry=False solves without the x = 0 / y = 0 planes; max_wall_time (s) stops
    after the frequency that passes it (attribute termination = wall_time_limit)."""
    kind, value, name = _case_input(case, text, source)

    def write(path):
        lines = _abreast._solve(kind, value, name, path, progress, use_symmetry, float(max_wall_time))
        _warn(lines, quiet)

    return _dataset_via_netcdf(write)


def simulate(scenario=None, *, text=None, source=None, quiet=False, progress=None, stop_on_non_finite=True,
             max_wall_time=math.inf):
    """Run a multibody scenario, as ``abreast simulate``, and return its time histories as an
    in-memory xarray.Dataset with the variables, dims and attributes of the CLI's NetCDF
    file: time (s), position (m, centre of gravity, global), orientation (quaternion w, x, y,
    z, body to global), velocity (m/s), angular_velocity (rad/s, global), joint_force (N) and
    joint_torque (N·m) (what body1 exerts on body2 at the joint point, global),
    kinetic_energy and potential_energy (J), constraint_violation (m or rad), and per force
    element (dim force_element) element_force (N), element_energy (J),
    element_power_conservative and element_power_non_conservative (W) with their sums
    power_conservative and power_non_conservative (docs/multibody.md); with floating
    bodies motion (time, body, dof: m and rad), the force components excitation_force,
    radiation_force, hydrostatic_force, drift_force, viscous_force (time, body, dof),
    wave_elevation (time, point), added_mass_infinite and retardation_kernel (kernel_time,
    radiating_dof, influenced_dof) (docs/python.md). Input and
    options as :func:`solve`; ``{k: v.values for k, v in ds.items()}`` gives a dict of numpy
    arrays."""
    kind, value, name = _case_input(scenario, text, source)

    def write(path):
        lines = _abreast._simulate(kind, value, name, path, progress, stop_on_non_finite, float(max_wall_time))
        _warn(lines, quiet)

    return _dataset_via_netcdf(write)


def merge_complex_values(ds):
    """The dataset with every variable that has a ``complex`` dimension (re, im) turned
    into a complex-valued one without it (as Capytaine's merge_complex_values)."""
    if "complex" not in ds.dims:
        return ds
    out = ds.copy()
    for name, v in ds.data_vars.items():
        if "complex" in v.dims:
            out[name] = v.sel(complex="re") + 1j * v.sel(complex="im")
            out[name].attrs = v.attrs
    return out.drop_dims("complex")


# ---- spectra and statistics ------------------------------------------------------------

_SPECTRUM_PARAMETERS = {
    "ittc": ("hs",),
    "ittc2": ("hs", "t1"),
    "pm": ("hs", "tp"),
    "bretschneider": ("hs", "tp"),
    "jonswap": ("hs", "tp", "gamma"),
}
_OPTIONAL = {"gamma"}
_WHAT = {"hs": "a significant wave height in m", "tp": "a peak period Tp in s", "t1": "a mean period T1 in s"}


def spectrum(kind, *, hs=None, tp=None, t1=None, gamma=None, omega=None, s=None, g=9.81):
    """A sea spectrum by the names of ``abreast stats --spectrum``: 'ittc' (hs), 'ittc2' (hs,
    t1), 'pm' / 'bretschneider' (hs, tp), 'jonswap' (hs, tp, gamma = 3.3), 'table' (omega,
    s). hs in m, tp and t1 in s, omega in rad/s, s in m²·s/rad, g in m/s² (ittc only).
    A parameter the spectrum does not take is an InputError, as on the command line."""
    given = {"hs": hs, "tp": tp, "t1": t1, "gamma": gamma}
    if kind == "table":
        for k, v in given.items():
            if v is not None:
                raise _input_error(k, "is not a parameter of spectrum table", "only the spectrum's own parameters")
        if omega is None or s is None:
            raise _input_error("omega, s", "missing for spectrum table", "the table's nodes (rad/s) and values (m²·s/rad)")
        return tabulated_spectrum(omega, s)
    if kind not in _SPECTRUM_PARAMETERS:
        raise _input_error("spectrum", f"unknown spectrum '{kind}'", "ittc, ittc2, pm, bretschneider, jonswap or table")
    if omega is not None or s is not None:
        raise _input_error("omega, s", f"given with spectrum {kind}", "spectrum table")
    allowed = _SPECTRUM_PARAMETERS[kind]
    for k, v in given.items():
        if v is None and k in allowed and k not in _OPTIONAL:
            raise _input_error(k, f"missing for spectrum {kind}", _WHAT[k])
        if v is not None and k not in allowed:
            raise _input_error(k, f"is not a parameter of spectrum {kind}", "only the spectrum's own parameters")
    if kind == "ittc":
        return ittc_spectrum(hs, g)
    if kind == "ittc2":
        return ittc2_spectrum(hs, t1)
    if kind == "pm":
        return pierson_moskowitz_spectrum(hs, tp)
    if kind == "bretschneider":
        return bretschneider_spectrum(hs, tp)
    return jonswap_spectrum(hs, tp, 3.3 if gamma is None else gamma)


# A band edge may sit on the grid's end up to round-off (as src/cli/stats.cpp).
_BAND_EDGE_REL_TOLERANCE = 1e-9


def _transfer_functions(ds):
    """(body, heading index, quantity, unit-less h per omega, point) in the order of
    ``abreast stats``: per body and heading its excitation forces then its RAOs (RAOs of
    held DOFs, identically zero, left out), then per heading every free-surface gauge."""
    import numpy as np

    def cplx(name):
        v = ds[name]
        return v.sel(complex="re").values + 1j * v.sel(complex="im").values

    dofs = [str(d) for d in ds["influenced_dof"].values]
    excitation = cplx("excitation_force")  # (omega, wave_direction, influenced_dof)
    rao = cplx("RAO") if "RAO" in ds else None  # (omega, wave_direction, radiating_dof)
    n_headings = ds.sizes["wave_direction"]
    out = []
    for body in (str(b) for b in ds["body"].values):
        for h in range(n_headings):
            for variable, values in (("excitation_force", excitation), ("RAO", rao)):
                if values is None:
                    continue
                for j, dof in enumerate(dofs):
                    owner, _, component = dof.rpartition("__")
                    if owner != body:
                        continue
                    series = values[:, h, j]
                    if variable == "RAO" and np.all(series == 0):
                        continue
                    out.append((body, h, f"{variable}:{component}", series, None))
    if "free_surface_elevation" in ds:
        eta = cplx("free_surface_elevation")  # (omega, wave_direction, point)
        px, py = ds["point_x"].values, ds["point_y"].values
        for h in range(n_headings):
            for p in range(eta.shape[2]):
                out.append(("", h, f"free_surface_elevation:{p}", eta[:, h, p], (float(px[p]), float(py[p]))))
    return out


def stats(results, spectrum, band=None):
    """Short-term statistics of every transfer function of a results file or Dataset in
    one sea state, as ``abreast stats --csv``: a pandas.DataFrame with the columns body,
    heading_deg, quantity, m0, significant_4sqrt_m0, significant_amplitude_2sqrt_m0,
    mean_period_s (plus point_x, point_y of gauges, m). m0 in unit² (N², (N·m)², m², rad²
    per the quantity), significant values in the unit, T1 in s; band = (w1, w2) rad/s within
    the results' frequencies."""
    import numpy as np
    import pandas as pd

    if not hasattr(results, "data_vars"):
        name = os.fspath(results)
        results = read_results(name)
    else:
        name = "the results"
    omega = results["omega"].values
    finite = omega[np.isfinite(omega) & (omega > 0)]
    if band is not None:
        lo, hi = float(band[0]), float(band[1])
        if not (math.isfinite(lo) and math.isfinite(hi)) or lo < 0 or not hi > lo:
            raise _input_error("band", f"({lo:g}, {hi:g}) is not a frequency band", "(w1, w2) in rad/s with 0 <= w1 < w2")
        if finite.size and (lo < finite[0] * (1 - _BAND_EDGE_REL_TOLERANCE) or hi > finite[-1] * (1 + _BAND_EDGE_REL_TOLERANCE)):
            raise _input_error(
                "band",
                f"[{lo:g}, {hi:g}] rad/s reaches outside the frequencies of {name} [{finite[0]:g}, {finite[-1]:g}] rad/s",
                "a band within the file's frequencies (the response is unknown outside them)")
    rows = []
    headings = results["wave_direction"].values
    for body, h, quantity, series, point in _transfer_functions(results):
        r = response_statistics(omega, series, spectrum, band)
        rows.append({
            "body": body,
            "heading_deg": float(headings[h]) * 180.0 / math.pi,
            "quantity": quantity,
            "m0": r["m0"],
            "significant_4sqrt_m0": r["significant_double_amplitude"],
            "significant_amplitude_2sqrt_m0": r["significant_amplitude"],
            "mean_period_s": r["mean_period"],
            "point_x": point[0] if point else math.nan,
            "point_y": point[1] if point else math.nan,
        })
    return pd.DataFrame(rows)
