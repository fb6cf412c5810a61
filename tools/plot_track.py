#!/usr/bin/env python3
"""Plot narrows track CSVs (from `narrows manoeuvre ... --track` or `narrows run`).

    tools/plot_track.py out/thesis-fig-4-3/*.csv -o tracks.png

Draws each track (east to the right, north up, in ship lengths if --lpp is given) and, beside
it, heading and speed against time. Needs matplotlib (`pip install matplotlib`).
"""
import argparse
import csv
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "x_m" not in rows[0]:
        sys.exit(f"{path}: not a narrows track CSV (no x_m column)")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("tracks", nargs="+")
    p.add_argument("-o", "--output", default="tracks.png")
    p.add_argument("--lpp", type=float, help="ship length, m, to plot in ship lengths")
    a = p.parse_args()
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("matplotlib is needed: pip install matplotlib")
    scale = a.lpp or 1.0
    unit = "L" if a.lpp else "m"
    fig, (ax, ah, av) = plt.subplots(1, 3, figsize=(15, 5))
    for path in a.tracks:
        t = read(path)
        label = path.rsplit("/", 1)[-1].removesuffix(".csv")
        ax.plot([y / scale for y in t["y_m"]], [x / scale for x in t["x_m"]], label=label)
        ah.plot(t["t_s"], t["heading_deg"], label=label)
        av.plot(t["t_s"], t["speed_kn"], label=label)
    ax.set_xlabel(f"east ({unit})")
    ax.set_ylabel(f"north ({unit})")
    ax.set_aspect("equal")
    ax.legend()
    ah.set_xlabel("t (s)")
    ah.set_ylabel("heading (deg)")
    av.set_xlabel("t (s)")
    av.set_ylabel("speed (kn)")
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
