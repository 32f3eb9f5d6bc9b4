#!/usr/bin/env bash
# `make demo`: the side-by-side validation study end to end (docs/validation.md).
# Two barges 2.47 m x 0.6 m x 0.1 m with a 0.12 m gap, held fixed
# (examples/two_barges_fixed.yaml), and the barge alone (examples/single_barge_fixed.yaml),
# 201 frequencies 5-9 rad/s, headings 0/30/60/90 deg, wave gauges in and beside the gap.
# Steps: solve both; sea-state statistics under the ITTC one-parameter spectrum
# (Hs = 0.04 m, band 5-9 rad/s); the table of significant Fx, Fy, Mz of the barge alone,
# barge1 and barge2 with their deviations from the barge alone; the figures. Third run: the
# pair again with a damping lid on the gap (examples/two_barges_fixed_damped.yaml,
# epsilon = 0.02), its gap-resonance peaks against the plain pair (out/damping_lid.txt)
# and figures drawing plain and damped together (out/figures_damping).
# Usage: scripts/demo.sh [ABREAST] [OUT_DIR]   (defaults build/abreast, out);
# DEMO_REUSE=1 skips the solves when OUT_DIR already holds the three results files.
# Then the reference job (examples/offloading/, docs/offloading.md): the FLNG on 8 chains and
# the LNG carrier alongside on hawsers and fenders, 4 loading arms, JONSWAP Hs 2.5 m, Tp 10 s,
# on the coarse panels: the BEM database of both hulls (the committed bem_coarse.nc, copied
# with the case and reused: its inputs digest matches; rebuilding it takes about 2 minutes of CPU),
# the static equilibrium, a 20-minute record (DEMO_DURATION seconds), its key answers
# and the HTML report OUT_DIR/offloading/report.html.
set -euo pipefail
ABREAST=${1:-build/abreast}
OUT=${2:-out}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PYTHON=/usr/bin/python3
SEA=(--spectrum ittc --hs 0.04 --band 5:9)
mkdir -p "$OUT"

now() { date +%s%N; }
t0=$(now)
declare -a STEPS=()
step() {  # step NAME COMMAND...: runs it, records its wall time
  local name=$1; shift
  local s; s=$(now)
  echo "== $name"
  "$@"
  STEPS+=("$(printf '%-54s %7.1f s' "$name" "$(( $(now) - s ))e-9")")
}

echo "== abreast demo: two fixed barges side by side vs one barge alone =="
if [ "${DEMO_REUSE:-0}" = 1 ] && [ -f "$OUT/two_barges_fixed.nc" ] && [ -f "$OUT/single_barge_fixed.nc" ] &&
  [ -f "$OUT/two_barges_fixed_damped.nc" ]; then
  echo "== DEMO_REUSE=1: statistics and figures of the existing $OUT/*.nc"
else
  step "solve two barges (examples/two_barges_fixed.yaml)" \
    "$ABREAST" solve "$HERE/examples/two_barges_fixed.yaml" -o "$OUT/two_barges_fixed.nc"
  step "solve barge alone (examples/single_barge_fixed.yaml)" \
    "$ABREAST" solve "$HERE/examples/single_barge_fixed.yaml" -o "$OUT/single_barge_fixed.nc"
  step "solve two barges, damping lid on the gap (examples/two_barges_fixed_damped.yaml)" \
    "$ABREAST" solve "$HERE/examples/two_barges_fixed_damped.yaml" -o "$OUT/two_barges_fixed_damped.nc"
fi

stats() {
  "$ABREAST" stats "$OUT/single_barge_fixed.nc" "${SEA[@]}" -o "$OUT/stats_single_barge.txt"
  "$ABREAST" stats "$OUT/single_barge_fixed.nc" "${SEA[@]}" --csv -o "$OUT/stats_single_barge.csv"
  "$ABREAST" stats "$OUT/two_barges_fixed.nc" "${SEA[@]}" --reference "$OUT/single_barge_fixed.nc" \
    -o "$OUT/stats_two_barges.txt"
  "$ABREAST" stats "$OUT/two_barges_fixed.nc" "${SEA[@]}" --reference "$OUT/single_barge_fixed.nc" --csv \
    -o "$OUT/stats_two_barges.csv"
}
step "statistics (ITTC Hs = 0.04 m, 5-9 rad/s)" stats

# The study's table: significant Fx, Fy, Mz (4 sqrt m0) per heading, each barge of the pair
# with its deviation from the barge alone.
table() {
  "$PYTHON" - "$OUT/stats_single_barge.csv" "$OUT/stats_two_barges.csv" "$OUT/forces_table" <<'PY'
import csv, sys
alone, pair, stem = sys.argv[1:4]
def rows(path):
    with open(path) as f:
        return {(r["body"], float(r["heading_deg"]), r["quantity"]): r for r in csv.DictReader(f)}
a, p = rows(alone), rows(pair)
names = {"Surge": ("Fx", "N"), "Sway": ("Fy", "N"), "Yaw": ("Mz", "N·m")}
headings = sorted({k[1] for k in p})
lines = [["heading_deg", "force", "unit", "alone", "barge1", "barge1_dev_pct", "barge2", "barge2_dev_pct"]]
for h in headings:
    for dof, (label, unit) in names.items():
        q = "excitation_force:" + dof
        ref = next(r for k, r in a.items() if k[1] == h and k[2] == q)
        b1, b2 = p[("barge1", h, q)], p[("barge2", h, q)]
        dev = lambda r: f"{float(r['deviation_pct']):+.1f}" if r["deviation_pct"] else "-"  # "-": alone is 0
        lines.append([f"{h:g}", label, unit, f"{float(ref['significant_4sqrt_m0']):.4g}",
                      f"{float(b1['significant_4sqrt_m0']):.4g}", dev(b1),
                      f"{float(b2['significant_4sqrt_m0']):.4g}", dev(b2)])
with open(stem + ".csv", "w") as f:
    f.writelines(",".join(l) + "\n" for l in lines)
head = ["heading (deg)", "force", "unit", "barge alone", "barge1", "dev (%)", "barge2", "dev (%)"]
body = [head] + lines[1:]
w = [max(len(r[i]) for r in body) for i in range(len(head))]
with open(stem + ".txt", "w") as f:
    f.write("Significant values 4*sqrt(m0) of the excitation, ITTC one-parameter spectrum Hs = 0.04 m,\n"
            "band 5-9 rad/s; deviation = 100 (pair - alone) / alone, '-' where the barge alone\n"
            "feels no such force (zero by symmetry, printed as numerical noise)\n\n")
    for r in body:
        f.write("  ".join(c.rjust(w[i]) if i != 1 and i != 2 else c.ljust(w[i]) for i, c in enumerate(r)).rstrip() + "\n")
print(open(stem + ".txt").read(), end="")
PY
}
step "table of significant Fx, Fy, Mz" table

step "figures (abreast plot)" \
  "$ABREAST" plot "$OUT/two_barges_fixed.nc" --reference "$OUT/single_barge_fixed.nc" -o "$OUT/figures"

# Plain vs damped: per heading, the peak |eta| at the gap centre (gauge 0) and the peak
# |Fy| of barge1, with their frequencies.
damping_table() {
  "$PYTHON" - "$OUT/two_barges_fixed.nc" "$OUT/two_barges_fixed_damped.nc" "$OUT/damping_lid.txt" <<'PY'
import math, sys
import numpy as np
import netCDF4
def load(path):
    with netCDF4.Dataset(path) as d:
        d.set_auto_mask(False)
        w = np.asarray(d["omega"][:], float)
        eta = np.asarray(d["free_surface_elevation"][:], float)
        F = np.asarray(d["excitation_force"][:], float)
        dofs = [str(s) for s in d["influenced_dof"][:]]
        return w, np.asarray(d["wave_direction"][:], float), eta[0] + 1j * eta[1], F[0] + 1j * F[1], dofs
w, beta, eta, F, dofs = load(sys.argv[1])
w2, beta2, eta2, F2, dofs2 = load(sys.argv[2])
fy = dofs.index("barge1__Sway")
rows = ["gap resonance, plain vs damping lid on the gap (epsilon = 0.02): peak over 5-9 rad/s",
        "heading (deg)  peak |eta(0,0)| plain @ omega   damped @ omega   change   peak |Fy barge1| plain (N/m)   damped   change"]
for h, b in enumerate(beta):
    e1, e2 = np.abs(eta[:, h, 0]), np.abs(eta2[:, h, 0])
    f1, f2 = np.abs(F[:, h, fy]), np.abs(F2[:, h, fy])
    i1, i2, j1, j2 = map(int, (np.argmax(e1), np.argmax(e2), np.argmax(f1), np.argmax(f2)))
    rows.append(f"{math.degrees(b):13g}  {e1[i1]:9.3f} @ {w[i1]:4.2f}        {e2[i2]:7.3f} @ {w2[i2]:4.2f}"
                f"   {100 * (e2[i2] / e1[i1] - 1):+6.1f} %   {f1[j1]:12.1f} @ {w[j1]:4.2f}       {f2[j2]:9.1f}"
                f"   {100 * (f2[j2] / f1[j1] - 1):+6.1f} %")
open(sys.argv[3], "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
PY
}
step "gap resonance: plain vs damping lid" damping_table
step "figures plain vs damped (abreast_plot.py --compare)" \
  "$PYTHON" "$HERE/scripts/abreast_plot.py" "$OUT/two_barges_fixed.nc" --compare "$OUT/two_barges_fixed_damped.nc" \
  --compare-label "damping lid eps 0.02" -o "$OUT/figures_damping"

# The reference job: the case and its committed database copied to OUT/offloading (reused there).
mkdir -p "$OUT/offloading"
cp "$HERE"/examples/offloading/*.yaml "$HERE"/examples/offloading/bem_coarse.nc "$OUT/offloading/"
step "reference job: database (reused), equilibrium, ${DEMO_DURATION:-1200} s of JONSWAP sea (examples/offloading)" \
  "$ABREAST" simulate "$OUT/offloading/offloading.yaml" -o "$OUT/offloading/run.nc" \
  --set simulation.duration="${DEMO_DURATION:-1200}"
step "reference job: report (abreast report)" \
  "$ABREAST" report "$OUT/offloading/run.nc" -o "$OUT/offloading/report.html"
answers() {
  "$PYTHON" - "$OUT/offloading/run.nc" <<'PY'
import sys
import numpy as np
import netCDF4
with netCDF4.Dataset(sys.argv[1]) as d:
    d.set_auto_mask(False)
    names = [str(s) for s in d["answer"][:]]
    st = np.asarray(d["answer_statistics"][:], float)  # (answer, statistic: mean std min max mpm)
    col = {str(s): i for i, s in enumerate(d["statistic"][:])}
    def row(name):
        return st[names.index(name)]
    print("key answers of the reference job (statistics after the wave ramp; mpm = most probable maximum)")
    arms = [str(a) for a in d["arm"][:]]
    print("  arm joint loads |F| (kN): max / mpm")
    for a in arms:
        cells = []
        for j in ("slew", "inboard", "outboard", "swivel"):
            r = row(f"joint_force:{a}_{j}:magnitude")
            cells.append(f"{j} {r[col['max']] / 1e3:6.1f}/{r[col['mpm']] / 1e3:6.1f}")
        print(f"    {a}: " + "  ".join(cells))
    ang = np.degrees(np.asarray(d["arm_angles"][:], float))  # (time, arm, angle)
    alarm = np.asarray(d["arm_time_beyond_alarm"][:], float)
    disc = np.asarray(d["arm_time_beyond_disconnect"][:], float)
    for k, a in enumerate(arms):
        rng = ", ".join(f"{n} {ang[:, k, i].min():.1f}..{ang[:, k, i].max():.1f}" for i, n in
                        enumerate(("slew", "inboard", "outboard")))
        print(f"  {a} envelope (deg): {rng}; beyond alarm {alarm[k].max():.1f} s, beyond disconnection {disc[k].max():.1f} s")
    for q in ("fairlead_tension", "element_force"):
        items = [n for n in names if n.startswith(q + ":")]
        worst = max(items, key=lambda n: row(n)[col["max"]])
        r = row(worst)
        print(f"  largest {q}: {worst.split(':')[1]} max {r[col['max']] / 1e3:.0f} kN, mpm {r[col['mpm']] / 1e3:.0f} kN")
    gw = np.asarray(d["gap_width"][:], float)
    rel = np.asarray(d["relative_motion"][:], float)
    print(f"  gap width {gw.min():.2f}..{gw.max():.2f} m (4.5 m at rest); relative yaw std {np.degrees(rel[:, 5].std()):.3f} deg")
    dmg = np.asarray(d["fatigue_damage_per_hour"][:], float)
    items = [str(s) for s in d["fatigue_item"][:]]
    k = int(np.argmax(dmg))
    print(f"  fatigue: largest damage per hour {dmg[k]:.3g} ({items[k]}): {1 / dmg[k] / 8766:.3g} years in this sea state")
    if "stability_time" in d.variables:  # the stability along the transfer (bodies with loading:)
        th = np.asarray(d["stability_time"][:], float)
        gmf = np.asarray(d["stability_GM_fluid"][:], float)  # (time, ship)
        ok = np.asarray(d["stability_criterion_pass"][:], int)  # (time, ship, criterion)
        cells = [f"{s} GM fluid {gmf[0, i]:.2f} -> {gmf[-1, i]:.2f} m" for i, s in enumerate(str(x) for x in d["stability_ship"][:])]
        print(f"  stability over the {th[-1]:g} h transfer: " + ", ".join(cells) +
              f"; IMO criteria {'all pass' if (ok != 0).all() else 'first failure ' + d.stability_first_failure}; "
              f"the run covers {d['stability_run_start_h'][0]:g}..{d['stability_run_end_h'][0]:.3g} h")
    util = np.asarray(d["rated_utilisation"][:], float)
    rated = [str(s) for s in d["rated_item"][:]]
    kinds = [str(s) for s in d["rated_kind"][:]]
    for kind in ("line", "hawser", "fender"):
        ks = [i for i in range(len(rated)) if kinds[i] == kind]
        if ks:
            i = max(ks, key=lambda i: util[i])
            print(f"  rated loads, {kind}s: largest utilisation {util[i]:.2f} ({rated[i]}; design load / allowed)")
PY
}
step "reference job: key answers" answers

echo
echo "== wrote"
echo "  results     $OUT/two_barges_fixed.nc, $OUT/single_barge_fixed.nc, $OUT/two_barges_fixed_damped.nc"
echo "  statistics  $OUT/stats_two_barges.{txt,csv}, $OUT/stats_single_barge.{txt,csv}"
echo "  table       $OUT/forces_table.{txt,csv}"
echo "  damping lid $OUT/damping_lid.txt, $OUT/figures_damping/*.png (plain solid, damped dotted)"
echo "  figures     $OUT/figures/*.png"
echo "  reference   $OUT/offloading/run.nc (the run), $OUT/offloading/bem_coarse.nc (its BEM database)"
echo "  report      $OUT/offloading/report.html (open it in a browser)"
echo "== time"
for s in "${STEPS[@]}"; do echo "  $s"; done
printf '  %-54s %7.1f s\n' "total" "$(( $(now) - t0 ))e-9"
