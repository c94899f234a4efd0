#!/usr/bin/env python3
"""Log-log plots of `medialoop study ev` (one PNG per valence): maximal-ball radius against
the parameter distance rho to the extraordinary vertex, one line per evaluator (the median
over that valence's EVs), inner and outer panels, the eigen-analysis slope as a dashed line.

    python3 scripts/plot_study.py DIR     # reads DIR/ev.csv, DIR/ev_fit.csv; writes DIR/ev_valence_N.png

Called by the command; exits 3 if matplotlib is missing."""
import csv
import math
import os
import statistics
import sys
from collections import defaultdict

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_study.py: matplotlib not found\n")
    sys.exit(3)


def evaluator_key(name):
    return (0, 0) if name == "exact" else (1, int(name.split(":")[1]))


def main(folder):
    # (valence, evaluator, side) -> rho -> [radius over EVs]
    data = defaultdict(lambda: defaultdict(list))
    evs = defaultdict(set)
    with open(os.path.join(folder, "ev.csv")) as f:
        for row in csv.DictReader(f):
            r = float(row["radius"])
            n = int(row["valence"])
            evs[n].add(row["vertex"])
            if math.isfinite(r) and r > 0:
                data[(n, row["evaluator"], row["side"])][float(row["rho"])].append(r)
    theory = {}
    with open(os.path.join(folder, "ev_fit.csv")) as f:
        for row in csv.DictReader(f):
            if row["evaluator"] == "exact" and row["side"] == "min":
                theory[int(row["valence"])] = float(row["theory"])
    evaluators = sorted({k[1] for k in data}, key=evaluator_key)
    cmap = plt.get_cmap("viridis")
    for n in sorted(evs):
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.8), sharey=True, dpi=90)
        for ax, side in zip(axes, ("inner", "outer")):
            bfr = [e for e in evaluators if e != "exact"]
            anchor = None
            for e in evaluators:
                pts = sorted(data.get((n, e, side), {}).items())
                if not pts:
                    continue
                rho = [p[0] for p in pts]
                rad = [statistics.median(p[1]) for p in pts]
                if e == "exact":
                    ax.plot(rho, rad, color="crimson", lw=2.2, marker="o", ms=3, label="exact", zorder=5)
                    anchor = (rho, rad)
                else:
                    c = cmap(bfr.index(e) / max(1, len(bfr) - 1) * 0.9)
                    ax.plot(rho, rad, color=c, lw=1.1, label=e.replace("bfr:", "bfr a="))
            t = theory.get(n)
            if t is not None and anchor is not None:
                # Anchored at the exact curve's value at the middle of the fit range.
                rho, rad = anchor
                i = min(range(len(rho)), key=lambda k: abs(math.log2(rho[k]) + 15))
                xs = [min(rho), max(rho)]
                ax.plot(xs, [rad[i] * (x / rho[i]) ** t for x in xs], "k--", lw=1,
                        label="theory rho^%.2f" % t)
            ax.set_xscale("log", base=2)
            ax.set_yscale("log")
            ax.set_xlabel("parameter distance rho to the EV")
            ax.set_title("%s maximal ball" % side)
            ax.grid(True, which="major", alpha=0.3)
        axes[0].set_ylabel("radius [D]")
        axes[1].legend(fontsize=6.5, loc="best", ncol=2)
        fig.suptitle("valence %d (%d EV%s; median over EVs; D = bounding-box diagonal)"
                     % (n, len(evs[n]), "" if len(evs[n]) == 1 else "s"), fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "ev_valence_%d.png" % n))
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    main(sys.argv[1])
