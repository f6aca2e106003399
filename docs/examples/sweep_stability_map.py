#!/usr/bin/env python3
# %% [markdown]
# # A stability map from Python (docs/python.md)
#
# Submits the seed's 100 x 100 sweep of run S1 over the upper body's inertias I_xx and I_yy, waits for it,
# reads its stored points and draws the map of the largest real part of the eigenvalues with the boundary
# where the verdict turns unstable (docs/rig.md, docs/results.md "sweep"). Cells as in `fsdyn plot`.
#
# Run:  FSDYN_ADDR=127.0.0.1:7450 python3 docs/examples/sweep_stability_map.py [OUT.png] [EXAMPLE]
# Needs: the client (pip install --no-build-isolation ./clients/python), matplotlib (python3-matplotlib).

# %%
import sys

import matplotlib

matplotlib.use("Agg")  # a file, no window; drop this line in a notebook
import matplotlib.pyplot as plt
import numpy as np

import fsdyn

out = sys.argv[1] if len(sys.argv) > 1 else "stability_map.png"
example = sys.argv[2] if len(sys.argv) > 2 else "rig/sweep_s1_ixx_iyy"
client = fsdyn.Client()  # $FSDYN_ADDR and $FSDYN_TOKEN

# %% Submit and wait (a few seconds: 10,000 linear stability analyses on a worker).
run = client.submit(example=example, labels={"notebook": "stability-map"})
print("submitted", run.id)
run.wait(check=True)
print(run.state, {k: v for k, v in run.summary.items() if not isinstance(v, str) or len(v) < 40})

# %% Read the points: one row per sweep point, the second axis fastest (docs/results.md "sweep").
h = run.history(as_frame=False)
p1, growth, verdict = h["param1"], h["max_real_part"], h["verdict"]
axes = run.spec["sweep"]["axes"]


def axis_label(axis):
    # The sweep stores parameters in SI (docs/results.md "sweep"); inertias are kg m^2, lengths m.
    name = axis["parameter"]
    unit = "kg m$^2$" if "inertia" in name else "kg" if name.endswith("mass") else "m" if "length" in name else "SI"
    return f"{name} [{unit}]"


# %% Plot: a heat map of max Re(lambda) for two axes, a curve for one; unstable where verdict == 2.
fig, ax = plt.subplots(figsize=(7, 5.5), constrained_layout=True)
if "param2" in h:
    p2 = h["param2"]
    n1, n2 = axes[0]["count"], axes[1]["count"]
    x, y = p1.reshape(n1, n2), p2.reshape(n1, n2)
    g, v = growth.reshape(n1, n2), verdict.reshape(n1, n2)
    lim = np.nanmax(np.abs(g))
    mesh = ax.pcolormesh(x, y, g, shading="nearest", cmap="RdBu_r", vmin=-lim, vmax=lim)
    fig.colorbar(mesh, ax=ax, label=r"max Re($\lambda$) [1/s]")
    ax.contour(x, y, (v == 2).astype(float), levels=[0.5], colors="k", linewidths=1.5)
    ax.set_ylabel(axis_label(axes[1]))
else:
    ax.plot(p1, growth, "-", color="#1f6fd1")
    ax.scatter(p1[verdict == 2], growth[verdict == 2], color="#d1495b", s=10, label="unstable", zorder=3)
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set_ylabel(r"max Re($\lambda$) [1/s]")
    ax.legend()
ax.set_xlabel(axis_label(axes[0]))
ax.set_title(run.title or run.id, fontsize=10)
fig.savefig(out, dpi=120)
print("wrote", out, f"({int((verdict == 2).sum())} of {len(verdict)} points unstable)")
