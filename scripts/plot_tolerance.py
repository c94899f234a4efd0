#!/usr/bin/env python3
"""Plot of `medialoop study tolerance`: the deviation of the medial points at the lifted control
vertices from their solution at the reference tolerance, per tolerance exponent m: RMSE (seed
Fig. 5.2), histograms (Fig. 5.3), and each deviation in units of tau against the radius
sensitivity 1 + |grad_q R| (Fig. 5.1, Eq. 5.2).

    python3 scripts/plot_tolerance.py DIR   # reads DIR/tolerance*.csv; writes DIR/tolerance.png

Called by the command; exits 3 if matplotlib is missing."""
import csv
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_tolerance.py: matplotlib not found\n")
    sys.exit(3)


def main(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "tolerance.csv"), newline="")))
    pts = list(csv.DictReader(open(os.path.join(folder, "tolerance_points.csv"), newline="")))
    tau = {int(r["tol_exp"]): float(r["tau_over_D"]) for r in rows}
    exps = sorted(tau)
    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(14, 4.4), dpi=110)
    data = [(int(r["tol_exp"]), float(r["rmse"]), float(r["max"]), float(r["median"]), float(r["rmse_nonsingular"]),
             float(r["p90"])) for r in rows if float(r["rmse"]) > 0]
    ax1.plot([d[0] for d in data], [d[1] for d in data], "o-", label="RMSE (all)")
    reg = [d for d in data if d[4] > 0]
    ax1.plot([d[0] for d in reg], [d[4] for d in reg], "D-", label="RMSE away from singular EVs")
    ax1.plot([d[0] for d in data], [d[2] for d in data], "s--", alpha=0.7, label="max")
    p90 = [d for d in data if d[5] > 0]
    ax1.plot([d[0] for d in p90], [d[5] for d in p90], "v-.", alpha=0.8, label="90th percentile")
    med = [d for d in data if d[3] > 0]
    ax1.plot([d[0] for d in med], [d[3] for d in med], "^:", alpha=0.7, label="median")
    ax1.plot(exps, [tau[m] for m in exps], "k-", lw=0.8, label="tau = 10^-m")
    ax1.set_yscale("log")
    ax1.set_xlabel("tolerance exponent m (tau = D 10^-m)")
    ax1.set_ylabel("|m_m - m_ref| / D")
    ax1.set_title("RMSE of the medial points (seed Fig. 5.2)")
    ax1.grid(alpha=0.3, which="both")
    ax1.legend(fontsize=8)
    devs = {m: [float(p["deviation"]) for p in pts if int(p["tol_exp"]) == m] for m in exps}
    floor = 1e-18
    shown = [m for m in exps if any(d > 0 for d in devs[m])]
    lo = min([math.log10(max(d, floor)) for m in shown for d in devs[m]] + [-16])
    hi = max([math.log10(max(d, floor)) for m in shown for d in devs[m]] + [-2])
    bins = [lo + (hi - lo) * i / 40 for i in range(41)]
    cmap = plt.get_cmap("viridis")
    for i, m in enumerate(shown):
        ax2.hist([math.log10(max(d, floor)) for d in devs[m]], bins=bins, histtype="step", lw=1.3,
                 color=cmap(i / max(1, len(shown) - 1)), label=f"m={m}")
    ax2.set_xlabel(f"log10 deviation / D (0 shown at {int(math.log10(floor))})")
    ax2.set_ylabel("medial points")
    ax2.set_title("histogram of the deviations (seed Fig. 5.3)")
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=7, ncol=2)
    xs_all, ys_all = [], []
    for i, m in enumerate(shown):
        sel = [p for p in pts if int(p["tol_exp"]) == m and float(p["deviation"]) > 0 and p["status"] != "singular"]
        xs = [1 + float(p["radius_gradient"]) for p in sel]
        ys = [float(p["deviation"]) / tau[m] for p in sel]
        xs_all += xs
        ys_all += ys
        ax3.scatter(xs, ys, s=5, color=cmap(i / max(1, len(shown) - 1)), label=f"m={m}")
    sing = [p for p in pts if p["status"] == "singular" and float(p["deviation"]) > 0 and int(p["tol_exp"]) in shown]
    if sing:
        ax3.scatter([1 + float(p["radius_gradient"]) for p in sing], [float(p["deviation"]) / tau[int(p["tol_exp"])] for p in sing],
                    s=14, marker="x", color="0.5", label="at singular EVs")
    if xs_all:
        g = [min(xs_all), max(xs_all)]
        ax3.plot(g, [10 * x for x in g], "r--", lw=1, label="10 tau (1 + |grad R|)")
    ax3.set_xscale("log")
    ax3.set_yscale("log")
    ax3.set_xlabel("1 + |grad_q R| (Eq. 5.2, dimensionless)")
    ax3.set_ylabel("deviation / tau")
    ax3.set_title("radius sensitivity (seed Fig. 5.1)")
    ax3.grid(alpha=0.3, which="both")
    ax3.legend(fontsize=7, ncol=2, markerscale=2)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "tolerance.png"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    main(sys.argv[1])
