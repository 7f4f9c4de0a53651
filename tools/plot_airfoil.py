#!/usr/bin/python3
"""Plots cl, cd, cm against angle of attack, one curve per Mach number.

Usage: plot_airfoil.py POLAR_CSV PNG_STEM TITLE
Reads the CSV written by `rotordyn airfoil show --plots` (columns mach, alpha_deg, cl, cd,
cm) and writes PNG_STEM.png (full -180..180 deg range) and PNG_STEM_zoom.png (-25..25 deg).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 4:
        sys.stderr.write(__doc__)
        return 2
    path, stem, title = sys.argv[1:4]
    curves = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            m = float(row["mach"])
            curves.setdefault(m, []).append(
                (float(row["alpha_deg"]), float(row["cl"]), float(row["cd"]), float(row["cm"])))
    labels = ["lift coefficient $c_l$ [-]", "drag coefficient $c_d$ [-]",
              "moment coefficient $c_m$ (c/4, nose up) [-]"]
    for suffix, xlim in (("", (-180, 180)), ("_zoom", (-25, 25))):
        fig, axes = plt.subplots(3, 1, figsize=(8, 10), sharex=True)
        for m in sorted(curves):
            pts = sorted(curves[m])
            pts = [p for p in pts if xlim[0] <= p[0] <= xlim[1]]
            if not pts:
                continue
            a = [p[0] for p in pts]
            for k, ax in enumerate(axes):
                ax.plot(a, [p[k + 1] for p in pts], marker=".", label=f"M = {m:g}")
        for k, ax in enumerate(axes):
            ax.set_ylabel(labels[k])
            ax.grid(True)
        axes[0].legend(fontsize="small", ncol=2)
        axes[0].set_title(title)
        axes[-1].set_xlabel("angle of attack α [deg]")
        axes[-1].set_xlim(*xlim)
        fig.tight_layout()
        fig.savefig(stem + suffix + ".png", dpi=110)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
