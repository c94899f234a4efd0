#!/usr/bin/env python3
"""Plot of `medialoop study compare`: Chamfer RMS of each method's inner MA to the reference
(both directions) against the foot-point level, log scale (seed Table 5.2).

    python3 scripts/plot_compare.py DIR     # reads DIR/compare.csv; writes DIR/compare.png

Called by the command; exits 3 if matplotlib is missing."""
import csv
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_compare.py: matplotlib not found\n")
    sys.exit(3)


def main(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "compare.csv"), newline="")))
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    for method in dict.fromkeys(r["method"] for r in rows):
        mine = sorted((int(r["level"]), float(r["chamfer_rms_to_reference"]), float(r["chamfer_rms_from_reference"]))
                      for r in rows if r["method"] == method)
        levels = [m[0] for m in mine]
        line, = ax.plot(levels, [m[1] for m in mine], "o-", label=f"{method}: to reference")
        ax.plot(levels, [m[2] for m in mine], "s--", color=line.get_color(), alpha=0.7, label=f"{method}: from reference")
    ax.set_yscale("log")
    ax.set_xlabel("foot-point level l")
    ax.set_ylabel("Chamfer RMS / D")
    ax.set_title("inner medial axis vs the smooth method at the reference level")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "compare.png"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    main(sys.argv[1])
