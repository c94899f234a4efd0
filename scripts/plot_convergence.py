#!/usr/bin/env python3
"""Plot of `medialoop study convergence`: per foot-point level, the lfs RMSE against the finest
level (seed Fig. 5.4), the RMS distance of the medial points at the lifted control vertices
from their finest-level position (ch. 5.1.1), and the time per level.

    python3 scripts/plot_convergence.py DIR   # reads DIR/convergence.csv; writes DIR/convergence.png

Called by the command; exits 3 if matplotlib is missing."""
import csv
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_convergence.py: matplotlib not found\n")
    sys.exit(3)


def positive(xs, ys):
    pts = [(x, y) for x, y in zip(xs, ys) if y > 0]
    return [p[0] for p in pts], [p[1] for p in pts]


def main(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "convergence.csv"), newline="")))
    levels = [int(r["level"]) for r in rows]
    finest = levels[-1]
    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(13, 4.2), dpi=110)
    x, y = positive(levels, [float(r["lfs_rmse"]) for r in rows])
    ax1.plot(x, y, "o-", label="lfs RMSE")
    x, y = positive(levels, [float(r["lfs_max_error"]) for r in rows])
    ax1.plot(x, y, "s--", alpha=0.7, label="lfs max error")
    ax1.set_yscale("log")
    ax1.set_xlabel("foot-point level l")
    ax1.set_ylabel(f"|lfs_l - lfs_{finest}| / D")
    ax1.set_title(f"lfs vs level {finest} (seed Fig. 5.4)")
    ax1.grid(alpha=0.3, which="both")
    ax1.legend(fontsize=8)
    for key, label, style in (("medial_rms_inner", "inner RMS", "o-"), ("medial_rms_outer", "outer RMS", "^-"),
                              ("medial_rms_nonsingular", "RMS away from singular EVs", "D-"),
                              ("medial_max", "max (both sides)", "s--")):
        x, y = positive(levels, [float(r[key]) for r in rows])
        if x:
            ax2.plot(x, y, style, label=label)
    ax2.set_yscale("log")
    ax2.set_xlabel("foot-point level l")
    ax2.set_ylabel(f"|m_l - m_{finest}| / D")
    ax2.set_title("medial points at the lifted control vertices")
    ax2.grid(alpha=0.3, which="both")
    ax2.legend(fontsize=8)
    ax3.plot(levels, [float(r["seconds"]) for r in rows], "o-", color="C3", label="wall time")
    cached = [(l, float(r["seconds"])) for l, r in zip(levels, rows) if r["from_cache"] == "1"]
    if cached:
        ax3.plot([c[0] for c in cached], [c[1] for c in cached], "x", color="k", ms=9, label="from cache")
    ax3.set_yscale("log")
    ax3.set_xlabel("foot-point level l")
    ax3.set_ylabel("seconds")
    ax3.set_title("time per level")
    ax3.grid(alpha=0.3, which="both")
    ax3.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "convergence.png"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    main(sys.argv[1])
