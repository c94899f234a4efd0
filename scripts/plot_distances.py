#!/usr/bin/env python3
"""Histogram of `medialoop evaluate` distances, both directions, log-scaled counts.

    python3 scripts/plot_distances.py DIR     # reads DIR/distances.csv; writes DIR/distances.png

Called by the command; exits 3 if matplotlib is missing."""
import csv
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_distances.py: matplotlib not found\n")
    sys.exit(3)

LABELS = {"candidate_to_surface": "candidate → limit surface", "surface_to_candidate": "limit surface → candidate"}


def main(folder):
    series = {}
    with open(os.path.join(folder, "distances.csv"), newline="") as f:
        for row in csv.DictReader(f):
            series.setdefault(row["direction"], []).append(float(row["distance_over_D"]))
    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
    hi = max((max(v) for v in series.values() if v), default=1.0) or 1.0
    for name, values in sorted(series.items()):
        ax.hist(values, bins=80, range=(0, hi), histtype="step", linewidth=1.5, label=f"{LABELS.get(name, name)} (n = {len(values)})")
    ax.set_yscale("log")
    ax.set_xlabel("distance / D")
    ax.set_ylabel("samples")
    ax.set_title("medialoop evaluate: distances between candidate and limit surface")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "distances.png"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    main(sys.argv[1])
