#!/usr/bin/env python3
"""Plot of `medialoop study mat`: the envelope's error to the limit surface over the number of
spheres of the simplified inner medial mesh (Q-MAT's curve), the full mesh as a line, and
Q-MAT's own simplification of the same mesh when qmat.csv is there.

    python3 scripts/plot_mat.py DIR   # reads DIR/mat.csv; writes DIR/mat.png

Called by the command; exits 3 if matplotlib is missing."""
import csv
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_mat.py: matplotlib not found\n")
    sys.exit(3)


def main(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "mat.csv"), newline="")))
    full = [r for r in rows if int(r["target"]) == 0]
    simple = [r for r in rows if int(r["target"]) > 0]
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=110)
    n = [int(r["vertices"]) for r in simple]
    for key, label, style in [("hausdorff_D", "Hausdorff (two-sided)", "o-"),
                              ("surface_to_envelope_D", "surface to envelope (max)", "s--"),
                              ("mean_surface_to_envelope_D", "surface to envelope (mean)", "^:"),
                              ("envelope_outside_D", "envelope outside the surface (max)", "v-.")]:
        ax.plot(n, [float(r[key]) for r in simple], style, label=label)
    qpath = os.path.join(folder, "qmat.csv")
    if os.path.exists(qpath):
        q = [r for r in csv.DictReader(open(qpath, newline="")) if int(r["target"]) > 0]
        if q:
            ax.plot([int(r["vertices"]) for r in q], [float(r["hausdorff_D"]) for r in q], "kx--",
                    label="Q-MAT on the same mesh: Hausdorff")
    if full:
        f = full[0]
        ax.axhline(float(f["hausdorff_D"]), color="grey", lw=0.8,
                   label="full mesh, %s spheres: %.2g" % (f["vertices"], float(f["hausdorff_D"])))
    for r in simple:
        if int(r["self_intersections"]) > 0:
            ax.annotate("%s crossing pairs" % r["self_intersections"], (int(r["vertices"]), float(r["hausdorff_D"])),
                        textcoords="offset points", xytext=(4, 6), fontsize=7, color="firebrick")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("spheres (vertices of the simplified medial mesh)")
    ax.set_ylabel("error / D")
    chi = sorted({r["euler_characteristic"] for r in rows})
    ax.set_title("envelope vs limit surface; medialoop: chi = %s at every count%s" %
                 (", ".join(chi), "" if len(chi) == 1 else " (differs!)"), fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "mat.png"))


if __name__ == "__main__":
    main(sys.argv[1])
