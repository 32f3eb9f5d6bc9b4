#!/usr/bin/python3
"""A self-contained HTML report of a simulation file of `abreast simulate` (RUN.nc).

Run by `abreast report RUN.nc -o report.html` (src/cli/report.cpp), or directly:
  /usr/bin/python3 abreast_report.py RUN.nc -o report.html
The page needs nothing else: every figure is a PNG drawn by matplotlib and embedded as a
base64 data URI, the style is inline, there is no script from the network (one inline script
marks each figure's rendered size into the DOM, `data-rendered="W x H"`, for the tests).
Sections, each written only when the file has what it needs (the rest is skipped with a note):
  run            scenario, version, termination, time step, records, warnings, the answers window
  motions        motion (time, body, dof) of the floating bodies; otherwise the COG displacement
                 position − position(t = 0) of every body
  joints         |joint_force| and |joint_torque| per joint, one figure per group: the joints
                 named armK_* form arm K (armK_slew, armK_inboard, armK_outboard, armK_swivel),
                 the others one group "other joints"
  arms           arm_angles (time, arm, arm_angle) with the arm_limits bands, and the time
                 beyond alarm / disconnection (variables of the loading-arm envelope)
  lines          fairlead and anchor tension per line (its MBL dashed when the
                 tension reaches half of it)
  elements       element_force of the springs, hawsers and fenders the answers list
  statistics     the answers table (answer_*: mean, std, min, max, mpm and the standard errors of mean and std per quantity)
  fatigue        fatigue_* (T-N curve, damage over the window, per hour, life in years)
  transfer       body_mass (time, body) and body_cog (time, body, xyz) along a cargo transfer,
                 a table at up to 7 instants; gz (.., heel) against heel when the file has it
The output is written to a temporary file beside the destination and renamed over it.
Exit codes: 0 done, 2 bad input file, 3 a Python module is missing.
"""
import argparse
import base64
import html
import io
import math
import os
import re
import sys
import tempfile

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import netCDF4
except ImportError as e:
    print(f"abreast report: {e}: install python3-matplotlib python3-netcdf4 (scripts/setup.sh)", file=sys.stderr)
    sys.exit(3)

DOFS = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
DPI = 80
SIMULATION_TITLE = "abreast multibody simulation"


class BadInput(Exception):
    pass


def strings(v):
    return [str(s) for s in v[:]]


class Run:
    """The variables of a simulation file that the report reads."""

    def __init__(self, path):
        try:
            self.ds = netCDF4.Dataset(path)
        except (OSError, RuntimeError) as e:
            raise BadInput(f"{path}: cannot open as NetCDF ({e})")
        self.ds.set_auto_mask(False)
        if getattr(self.ds, "title", "") != SIMULATION_TITLE or "time" not in self.ds.variables:
            raise BadInput(f"{path}: not a simulation file of abreast simulate (title '{SIMULATION_TITLE}')")
        self.v = self.ds.variables
        self.t = np.asarray(self.v["time"][:], dtype=float)
        self.bodies = strings(self.v["body"]) if "body" in self.v else []
        self.joints = strings(self.v["joint"]) if "joint" in self.v else []

    def has(self, *names):
        return all(n in self.v for n in names)

    def array(self, name):
        return np.asarray(self.v[name][:], dtype=float)

    def attr(self, name, default=""):
        return getattr(self.ds, name, default)


def figure_html(fig, caption):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    data = base64.b64encode(buf.getvalue()).decode("ascii")
    return (f'<figure><img class="figure" alt="{html.escape(caption)}" src="data:image/png;base64,{data}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>\n")


def table_html(table_id, header, rows):
    out = [f'<table id="{table_id}"><thead><tr>' + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr></thead><tbody>"]
    for r in rows:
        out.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>")
    out.append("</tbody></table>\n")
    return "".join(out)


def num(x, digits=4):
    x = float(x)
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:.{digits}g}"


def skipped(what):
    return f'<p class="skipped">{html.escape(what)}</p>\n'


def section_run(r):
    rows = [
        ["scenario", str(r.attr("scenario"))],
        ["abreast version", str(r.attr("abreast_version"))],
        ["termination", str(r.attr("termination", "(not recorded)"))],
        ["time step (s)", num(r.attr("time_step", float("nan")))],
        ["records", str(len(r.t))],
        ["simulated time (s)", f"{num(r.t[0])} … {num(r.t[-1])}" if len(r.t) else "none"],
        ["max constraint violation", num(r.attr("constraint_violation_max", float("nan")), 3)],
        ["bodies", ", ".join(r.bodies) or "none"],
        ["joints", str(len(r.joints))],
    ]
    if "answers_start_time" in r.ds.ncattrs():
        rows.append(["statistics window (s)", f"{num(r.attr('answers_start_time'))} … {num(r.attr('answers_end_time'))} "
                     "(the t = 0 record and the wave ramp left out)"])
    out = "<h2 id='run'>Run</h2>\n" + table_html("run-table", ["", "value"], rows)
    warnings = [w for w in str(r.attr("warnings", "")).split("\n") if w.strip()]
    if warnings:
        out += "<h3>Warnings</h3><ul>" + "".join(f"<li>{html.escape(w)}</li>" for w in warnings) + "</ul>\n"
    return out


def section_motions(r):
    out = "<h2 id='motions'>Motions</h2>\n"
    if r.has("motion"):
        m = r.array("motion")  # time, body, dof
        for b, name in enumerate(r.bodies):
            fig, axes = plt.subplots(2, 3, figsize=(11, 5), sharex=True)
            for k, ax in enumerate(axes.flat):
                y = m[:, b, k] if k < 3 else np.degrees(m[:, b, k])
                ax.plot(r.t, y, lw=0.8)
                ax.set_title(DOFS[k])
                ax.set_ylabel("m" if k < 3 else "deg")
                ax.grid(alpha=0.3)
            for ax in axes[1]:
                ax.set_xlabel("t (s)")
            fig.suptitle(f"{name}: motion of the reference point (COG)")
            out += figure_html(fig, f"Motion of {name}")
        return out
    if r.has("position") and r.bodies:
        p = r.array("position")
        fig, axes = plt.subplots(1, 3, figsize=(11, 3), sharex=True)
        for k, ax in enumerate(axes):
            for b, name in enumerate(r.bodies):
                ax.plot(r.t, p[:, b, k] - p[0, b, k], lw=0.8, label=name)
            ax.set_title("xyz"[k] + " − x(0)")
            ax.set_xlabel("t (s)")
            ax.set_ylabel("m")
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=7)
        return out + figure_html(fig, "COG displacement of every body")
    return out + skipped("No bodies in this run.")


def joint_groups(joints):
    groups = {}
    for j in joints:
        m = re.match(r"^(arm\d+)_", j)
        groups.setdefault(m.group(1) if m else "other joints", []).append(j)
    return groups


def section_joints(r):
    out = "<h2 id='joints'>Joint loads</h2>\n"
    if not r.joints or not r.has("joint_force", "joint_torque"):
        return out + skipped("No joints in this run.")
    f = np.linalg.norm(r.array("joint_force"), axis=2)
    m = np.linalg.norm(r.array("joint_torque"), axis=2)
    index = {j: i for i, j in enumerate(r.joints)}
    for group, names in joint_groups(r.joints).items():
        fig, axes = plt.subplots(1, 2, figsize=(11, 3.2), sharex=True)
        for name in names:
            axes[0].plot(r.t[1:], f[1:, index[name]] / 1e3, lw=0.8, label=name)
            axes[1].plot(r.t[1:], m[1:, index[name]] / 1e3, lw=0.8, label=name)
        axes[0].set_title("|force| body1 on body2")
        axes[0].set_ylabel("kN")
        axes[1].set_title("|moment| about the joint point")
        axes[1].set_ylabel("kN m")
        for ax in axes:
            ax.set_xlabel("t (s)")
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=7)
        fig.suptitle(group)
        out += figure_html(fig, f"Joint loads: {group}")
    return out


def section_arms(r):
    out = "<h2 id='arms'>Loading-arm envelope</h2>\n"
    if not r.has("arm", "arm_angle", "arm_angles"):
        return out + skipped("No loading-arm envelope in this file (arm_angles).")
    arms, angles = strings(r.v["arm"]), strings(r.v["arm_angle"])
    a = r.array("arm_angles")  # time, arm, angle
    lim = r.array("arm_limits") if r.has("arm_limits") else None
    lim_names = strings(r.v["arm_limit"]) if r.has("arm_limit") else []
    fig, axes = plt.subplots(1, len(angles), figsize=(11, 3.2), sharex=True, squeeze=False)
    for k, ax in enumerate(axes[0]):
        for i, name in enumerate(arms):
            line, = ax.plot(r.t, np.degrees(a[:, i, k]), lw=0.8, label=name)
            if lim is not None:
                for li, ln in enumerate(lim_names):
                    ax.axhline(np.degrees(lim[i, k, li]), color=line.get_color(), lw=0.6,
                               ls="--" if ln.startswith("alarm") else ":")
        ax.set_title(angles[k])
        ax.set_xlabel("t (s)")
        ax.set_ylabel("deg")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Arm angles; alarm (dashed) and disconnection (dotted) bands")
    out += figure_html(fig, "Loading-arm angles and envelope")
    rows = []
    for i, name in enumerate(arms):
        row = [name]
        for var in ("arm_time_beyond_alarm", "arm_time_beyond_disconnect"):
            row.append(", ".join(num(x) for x in r.array(var)[i]) if r.has(var) else "")
        row.append(num(r.array("arm_first_disconnect_time")[i]) if r.has("arm_first_disconnect_time") else "")
        rows.append(row)
    out += table_html("arm-table", ["arm", f"time beyond alarm (s; {', '.join(angles)})",
                                    "time beyond disconnection (s)", "first disconnection (s)"], rows)
    return out


def section_lines(r):
    out = "<h2 id='lines'>Mooring lines</h2>\n"
    if not r.has("line", "fairlead_tension"):
        return out + skipped("No mooring lines in this run.")
    lines = strings(r.v["line"])
    ft = r.array("fairlead_tension")
    at = r.array("anchor_tension") if r.has("anchor_tension") else None
    mbl = r.array("line_mbl") if r.has("line_mbl") else None
    fig, axes = plt.subplots(1, 2 if at is not None else 1, figsize=(11, 3.2), sharex=True, squeeze=False)
    for i, name in enumerate(lines):
        line, = axes[0][0].plot(r.t, ft[:, i] / 1e3, lw=0.8, label=name)
        if at is not None:
            axes[0][1].plot(r.t, at[:, i] / 1e3, lw=0.8, label=name)
        # The MBL, dashed, when it is within the plotted range's scale (else it squashes the curves).
        if mbl is not None and np.isfinite(mbl[i]) and np.nanmax(ft[:, i]) > 0.5 * mbl[i]:
            axes[0][0].axhline(mbl[i] / 1e3, color=line.get_color(), ls="--", lw=0.6)
    axes[0][0].set_title("Fairlead tension")
    if at is not None:
        axes[0][1].set_title("Anchor tension")
    for ax in axes[0]:
        ax.set_xlabel("t (s)")
        ax.set_ylabel("kN")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7, ncol=2)
    return out + figure_html(fig, "Line tensions")


def answer_rows(r):
    if not r.has("answer", "answer_statistics"):
        return []
    q, it, c, u = (strings(r.v[n]) for n in ("answer_quantity", "answer_item", "answer_component", "answer_unit"))
    s = r.array("answer_statistics")
    return [dict(quantity=q[i], item=it[i], component=c[i], unit=u[i], values=s[i]) for i in range(len(q))]


def section_elements(r, answers):
    out = "<h2 id='elements'>Springs, hawsers and fenders</h2>\n"
    items = [a["item"] for a in answers if a["quantity"] == "element_force"]
    if not items or not r.has("force_element", "element_force"):
        return out + skipped("No springs, hawsers or fenders in this run.")
    names = strings(r.v["force_element"])
    ef = r.array("element_force")
    fig, ax = plt.subplots(figsize=(11, 3.2))
    for name in items:
        ax.plot(r.t[1:], ef[1:, names.index(name)] / 1e3, lw=0.8, label=name)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("kN")
    ax.set_title("Element force (tension, reaction)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=3)
    return out + figure_html(fig, "Spring, hawser and fender forces")


def section_statistics(r, answers):
    out = "<h2 id='statistics'>Statistics</h2>\n"
    if not answers:
        return out + skipped("No statistics in this file (written by abreast simulate since issue 14).")
    stats = strings(r.v["statistic"])
    titles = {"joint_force": "Joint forces", "joint_torque": "Joint moments", "element_force": "Springs, hawsers, fenders",
              "fairlead_tension": "Fairlead tensions", "anchor_tension": "Anchor tensions", "motion": "Motions"}
    quantities = []
    for a in answers:
        if a["quantity"] not in quantities:
            quantities.append(a["quantity"])
    for qn in quantities:
        rows = []
        for a in answers:
            if a["quantity"] != qn:
                continue
            rows.append([a["item"], a["component"], a["unit"]] + [num(x) for x in a["values"]])
        out += f"<h3>{html.escape(titles.get(qn, qn))}</h3>\n"
        out += table_html(f"statistics-{qn}", ["item", "component", "unit"] + stats, rows)
    return out


def section_fatigue(r):
    out = "<h2 id='fatigue'>Fatigue</h2>\n"
    if not r.has("fatigue_item", "fatigue_damage_per_hour"):
        return out + skipped("No fatigue items in this file (lines or hawsers with an mbl).")
    names = strings(r.v["fatigue_name"])
    q = strings(r.v["fatigue_quantity"])
    curve = strings(r.v["fatigue_tn_curve"])
    cols = {n: r.array(n) for n in ("fatigue_mbl", "fatigue_M", "fatigue_K", "fatigue_mean_ratio", "fatigue_cycles",
                                    "fatigue_damage", "fatigue_damage_per_hour")}
    rows = []
    for i, name in enumerate(names):
        dph = cols["fatigue_damage_per_hour"][i]
        life = 1.0 / (dph * 8766.0) if dph > 0 else float("inf")
        rows.append([name, q[i], curve[i], num(cols["fatigue_mbl"][i] / 1e3), num(cols["fatigue_M"][i], 3),
                     num(cols["fatigue_K"][i]), num(cols["fatigue_mean_ratio"][i], 3), num(cols["fatigue_cycles"][i]),
                     num(cols["fatigue_damage"][i], 3), num(dph, 3), num(life, 3)])
    return out + table_html("fatigue-table", ["item", "quantity", "T-N curve", "MBL (kN)", "M", "K", "mean / MBL",
                                              "cycles", "damage", "damage per hour", "life (years, this sea state)"], rows)


def section_rated(r):
    out = "<h2 id='rated'>Rated loads</h2>\n"
    if not r.has("rated_item", "rated_utilisation"):
        return out + skipped("No rated items in this file (lines or hawsers with an mbl, fenders).")
    names = strings(r.v["rated_name"])
    q = strings(r.v["rated_quantity"])
    kind = strings(r.v["rated_kind"])
    basis = strings(r.v["rated_basis"])
    cols = {n: r.array(n) for n in ("rated_load", "rated_allowed", "rated_max", "rated_mpm", "rated_design",
                                    "rated_utilisation", "rated_safety_factor", "rated_pass")}
    rows = []
    for i, name in enumerate(names):
        rows.append([name, q[i], kind[i], num(cols["rated_load"][i] / 1e3), num(cols["rated_allowed"][i] / 1e3),
                     num(cols["rated_max"][i] / 1e3), num(cols["rated_mpm"][i] / 1e3), num(cols["rated_design"][i] / 1e3),
                     num(cols["rated_utilisation"][i], 3), num(cols["rated_safety_factor"][i], 3),
                     "pass" if cols["rated_pass"][i] == 1 else "EXCEEDED", basis[i]])
    return out + table_html("rated-table", ["item", "quantity", "kind", "rated (kN)", "allowed (kN)", "max (kN)",
                                            "MPM (kN)", "design (kN)", "utilisation", "safety factor", "check",
                                            "allowed load"], rows)


def section_transfer(r):
    out = "<h2 id='transfer'>Stability along the transfer</h2>\n"
    have_mass = r.has("body_mass")
    have_gz = r.has("gz", "heel")
    if not have_mass and not have_gz:
        return out + skipped("No transfer in this run (body_mass, gz).")
    if have_mass:
        mass = r.array("body_mass")  # time, body
        cog = r.array("body_cog") if r.has("body_cog") else None
        fig, ax = plt.subplots(figsize=(11, 3))
        for b, name in enumerate(r.bodies):
            ax.plot(r.t, mass[:, b] / 1e6, lw=0.9, label=name)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("mass (kt)")
        ax.set_title("Body mass along the transfer")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        out += figure_html(fig, "Body mass along the transfer")
        picks = sorted(set(np.linspace(0, len(r.t) - 1, min(7, len(r.t))).round().astype(int)))
        rows = []
        for k in picks:
            for b, name in enumerate(r.bodies):
                c = cog[k, b] if cog is not None else [float("nan")] * 3
                rows.append([num(r.t[k]), name, num(mass[k, b] / 1e3, 6), num(c[0]), num(c[1]), num(c[2])])
        out += table_html("transfer-table", ["t (s)", "body", "mass (t)", "COG x (m)", "COG y (m)", "COG z (m)"], rows)
    if have_gz:
        heel = np.degrees(r.array("heel"))
        gz = r.array("gz")
        fig, ax = plt.subplots(figsize=(6, 3.5))
        gz2 = gz.reshape(-1, gz.shape[-1])
        for k in range(gz2.shape[0]):
            ax.plot(heel, gz2[k], lw=0.8)
        ax.set_xlabel("heel (deg)")
        ax.set_ylabel("GZ (m)")
        ax.grid(alpha=0.3)
        out += figure_html(fig, "GZ curves")
    return out


STYLE = """body{font-family:sans-serif;margin:1.5em;max-width:1200px;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1em;font-size:0.85em}
th,td{border:1px solid #bbb;padding:2px 6px;text-align:right}th{background:#eee}
td:first-child,th:first-child{text-align:left}img.figure{max-width:100%}
figure{margin:0.5em 0}figcaption{font-size:0.8em;color:#555}.skipped{color:#777;font-style:italic}"""

# Marks the rendered size of every figure once the page has loaded (read by the tests through
# `chromium --headless --dump-dom`): data-rendered="W x H" (naturalWidth x naturalHeight of a
# decoded image, 0 x 0 when it failed), and #render-check with the counts.
SCRIPT = """window.addEventListener('load', function () {
  var imgs = document.querySelectorAll('img.figure'), ok = 0;
  imgs.forEach(function (im) {
    var w = im.complete ? im.naturalWidth : 0, h = im.complete ? im.naturalHeight : 0;
    im.setAttribute('data-rendered', w + ' x ' + h);
    if (w > 0 && h > 0) ok++;
  });
  var d = document.getElementById('render-check');
  d.setAttribute('data-figures', imgs.length);
  d.setAttribute('data-decoded', ok);
  d.setAttribute('data-tables', document.querySelectorAll('table').length);
});"""


def report(path):
    r = Run(path)
    answers = answer_rows(r)
    body = [f"<h1>abreast run report: {html.escape(os.path.basename(path))}</h1>\n",
            '<nav>' + " · ".join(f'<a href="#{s}">{s}</a>' for s in
                                 ("run", "motions", "joints", "arms", "lines", "elements", "statistics", "fatigue", "rated", "transfer")) + "</nav>\n",
            section_run(r), section_motions(r), section_joints(r), section_arms(r), section_lines(r),
            section_elements(r, answers), section_statistics(r, answers), section_fatigue(r), section_rated(r),
            section_transfer(r),
            '<div id="render-check"></div>\n']
    return ("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
            f"<title>abreast report: {html.escape(os.path.basename(path))}</title><style>{STYLE}</style></head>\n<body>\n"
            + "".join(body) + f"<script>{SCRIPT}</script>\n</body></html>\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run")
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args()
    try:
        page = report(a.run)
    except BadInput as e:
        print(f"abreast report: {e}", file=sys.stderr)
        sys.exit(2)
    out = os.path.abspath(a.output)
    fd, tmp = tempfile.mkstemp(prefix=".report.", suffix=".tmp", dir=os.path.dirname(out))
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(page)
        os.chmod(tmp, 0o644)
        os.replace(tmp, out)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


if __name__ == "__main__":
    main()
