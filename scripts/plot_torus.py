#!/usr/bin/env python3
"""Plots of `medialoop study torus`: the signed distance of the limit surface's x-z section
samples to the analytic torus with the leading-order Loop offset (seed Fig. 5.9), and the inner
MA's x-z section of each method near the analytic circle point (R, 0) (Fig. 5.11).

    python3 scripts/plot_torus.py DIR   # reads DIR/torus_*.csv, DIR/summary.json;
                                        # writes DIR/torus_section.png, DIR/torus_ma_section.png

Called by the command; exits 3 if matplotlib is missing."""
import csv
import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_torus.py: matplotlib not found\n")
    sys.exit(3)


def main(folder):
    summary = json.load(open(os.path.join(folder, "summary.json")))
    P = summary["parameters"]
    R = P["R"]
    name = f"TORUS{P['u']}x{P['v']}"
    rows = list(csv.DictReader(open(os.path.join(folder, "torus_section.csv"), newline="")))
    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
    ang = [float(r["angle_deg"]) for r in rows]
    ax.plot(ang, [float(r["distance"]) for r in rows], "-", lw=1.6, label=f"limit surface ({len(rows)} samples)")
    ax.plot(ang, [float(r["predicted"]) for r in rows], "--", lw=1, color="k",
            label="-(h_u² (R + r cos v) cos v + h_v² r) / 6")
    ax.axhline(0, color="grey", lw=0.6)
    ax.set_xlabel("tube angle v (degrees; 0 = outer equator, 180 = inner)")
    ax.set_ylabel("signed distance to the torus (model units; < 0 inside)")
    D = summary["diameter"]
    sec = ax.secondary_yaxis("right", functions=(lambda y: y / D, lambda y: y * D))
    sec.set_ylabel("signed distance / D")
    ax.set_title(f"{name}: x-z section vs the analytic torus (seed Fig. 5.9)")
    ax.set_xlim(0, 360)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "torus_section.png"))

    pts = list(csv.DictReader(open(os.path.join(folder, "torus_ma_section.csv"), newline="")))
    seg = summary["predicted_ma_segment"]
    on_section = []
    path = os.path.join(folder, "torus_ma_points.csv")
    if os.path.exists(path):
        on_section = [q for q in csv.DictReader(open(path, newline="")) if q["method"] == "smooth"]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5.2), dpi=110)
    markers = {"smooth": ("o", 9), "poles": ("^", 7), "shrinking-points": ("s", 6), "sampling2d": ("x", 12)}
    for ax, zoom in ((ax1, False), (ax2, True)):
        for method in dict.fromkeys(p["method"] for p in pts):
            xs = [float(p["x"]) - R for p in pts if p["method"] == method]
            zs = [float(p["z"]) for p in pts if p["method"] == method]
            m, s = markers.get(method, ("+", 8))
            ax.scatter(xs, zs, marker=m, s=s, label=f"{method} ({len(xs)})", alpha=0.8)
        ax.plot([seg["shift"], seg["shift"]], [-seg["z_half_length"], seg["z_half_length"]], "k-", lw=2.5, alpha=0.5,
                label="predicted MA segment")
        if on_section and zoom:
            for status, style in (("converged", dict(marker="o", facecolors="k", edgecolors="k")),
                                  ("focal", dict(marker="o", facecolors="none", edgecolors="r"))):
                sel = [q for q in on_section if q["status"] == status]
                if sel:
                    ax.scatter([float(q["rho"]) - R for q in sel], [float(q["z"]) for q in sel], s=22, lw=1,
                               label=f"smooth medial points, |(x, y)| - R: {status} ({len(sel)})", **style)
        ax.plot([0], [0], "r*", ms=14, label="analytic MA (circle of radius R)")
        ax.set_xlabel("x - R (model units)")
        top = ax.secondary_xaxis("top", functions=(lambda x: x / D, lambda x: x * D))
        top.set_xlabel("x - R in D")
        ax.set_ylabel("z (model units)")
        ax.grid(alpha=0.3)
        ax.set_aspect("equal", adjustable="datalim")
        if zoom:
            ref = max(abs(seg["shift"]), seg["z_half_length"]) * 2.2
            ax.set_xlim(-ref, ref)
            ax.set_ylim(-ref, ref)
            ax.set_title("zoom: section points and medial points near y = 0")
            ax.legend(fontsize=7, loc="upper right")
        else:
            ax.set_title(f"{name}: inner MA x-z section (seed Fig. 5.11)")
            ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "torus_ma_section.png"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    main(sys.argv[1])
