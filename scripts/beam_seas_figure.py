#!/usr/bin/python3
"""Figure of docs/offloading.md "Beam seas": the arm-to-arm difference of the swivel's
horizontal force across the gap (arm4 - arm1 and arm3 - arm2) against what the arm's hand
statics predict from the ships' relative yaw (dF_y/dy = -2005 N per m of reach,
mbd::arm_statics, tests/offloading/test_offloading_beam_seas.cpp; the manifold of an arm at x
moves x*psi across the gap).
  abreast simulate examples/offloading/offloading.yaml -o beam.nc --set waves.heading_deg=90 \
      --set 'waves.spreading={type: cos2s, s: 10, directions: 11}'
  /usr/bin/python3 scripts/beam_seas_figure.py beam.nc docs/figures/offloading_beam_seas.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

DFY_DY = -2005.4  # N/m, swivel F_y per m of the manifold's move across the gap (arm_statics)

ds = xr.open_dataset(sys.argv[1])
t = ds.time.values
sel = (t >= 100.0) & (t <= 400.0)
yaw = ds.relative_motion.sel(dof="Yaw").values
F = {k: ds.joint_force.sel(joint=f"arm{k}_swivel", xyz="y").values for k in range(1, 5)}
fig, ax = plt.subplots(2, 1, figsize=(7.0, 4.6), sharex=True)
ax[0].plot(t[sel], np.degrees(yaw[sel]), "k", lw=0.9)
ax[0].set_ylabel("relative yaw (deg)")
ax[0].grid(alpha=0.3)
for (a, b, dx, c) in [(4, 1, 15.0, "C0"), (3, 2, 5.0, "C1")]:
    d = F[a] - F[b]
    d = d - d[t >= 30].mean()
    p = DFY_DY * dx * (yaw - yaw[t >= 30].mean())
    ax[1].plot(t[sel], d[sel], c, lw=1.0, label=f"arm{a} - arm{b} (simulated)")
    ax[1].plot(t[sel], p[sel], c + "--", lw=1.0, label=f"statics x {dx:g} m x relative yaw")
ax[1].set_ylabel("swivel $F_y$ difference (N)")
ax[1].set_xlabel("time (s)")
ax[1].grid(alpha=0.3)
ax[1].legend(fontsize=7, ncol=2, loc="upper right")
fig.suptitle("Beam sea 90°, cos-2s s = 10: arm-to-arm swivel force vs relative yaw", fontsize=9)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)
