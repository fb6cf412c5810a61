#!/usr/bin/env python3
"""Sail each ship alone on every route of a fairway and report how it went.

    tools/lone_ships.py FAIRWAY --ship NAME:KN [--ship NAME:KN ...] [--helm 'key = value' ...]
                        [--narrows target/release/narrows] [--duration-s 6000]

Every ship sails alone, at its speed, from every end of the fairway (its entrances, berths,
anchorages, and any node on one leg only) to every other end it can reach (one-way legs
counted one way), with the route helmsman and the run's defaults. A route with a bend the
ship cannot turn through is refused by narrows (`[traffic.helm] unfit_bends`) and counted
apart. Each line gives the transit's status, its bank contacts and groundings, and how far
it was off its path (its lane, and the arc of each planned turn): the largest distance (m)
and the largest share of the bottom width of the leg it was on (the transit table's
max_off_lane_of_width). The last line counts the transits that arrived with no bank contact
or grounding and within a quarter of each leg's width. The exit code is 0 whatever the
outcome (a measurement, not a test); 2 for bad arguments.
"""

import argparse
import csv
import os
import subprocess
import sys
import tempfile

ENDS = {"entrance", "berth", "anchorage"}


def fairway_graph(narrows, path):
    """Nodes (id -> kind) and legs (from, to, one_way) from `narrows fairway`."""
    out = subprocess.run([narrows, "fairway", path], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"error: {path}: {out.stderr.strip()}")
    nodes, legs, section = {}, [], None
    for line in out.stdout.splitlines():
        words = line.split()
        if line.endswith(" nodes:"):
            section = "nodes"
        elif line.endswith(" legs:"):
            section = "legs"
        elif not line.startswith("  ") or not words:
            section = None if not line.strip() else section
        elif section == "nodes":
            nodes[words[0]] = words[1]
        elif section == "legs" and "->" in words:
            k = words.index("->")
            legs.append((words[k - 1], words[k + 1], line.rstrip().endswith("one_way")))
    return nodes, legs


def ends(nodes, legs):
    degree = {n: 0 for n in nodes}
    for a, b, _ in legs:
        degree[a] += 1
        degree[b] += 1
    return [n for n, kind in nodes.items() if kind in ENDS or degree[n] == 1]


def sail(narrows, fairway, ship, kn, origin, to, helm, duration_s, work):
    scenario = os.path.join(work, "lone.toml")
    with open(scenario, "w") as f:
        f.write(
            f"""[scenario]
name = "lone"
dt_s = 0.2
duration_s = {duration_s}
[water]
fairway = "{os.path.abspath(fairway)}"
[traffic]
route_by = "time"
{("[traffic.helm]" + chr(10) + chr(10).join(helm)) if helm else ""}
[[traffic.fleet]]
ship = "{ship}"
speed_kn = {kn}
[[traffic.arrivals]]
at = "{origin}"
times_s = [0.0]
to = [{{ node = "{to}" }}]
"""
        )
    out = os.path.join(work, "out")
    run = subprocess.run(
        [narrows, "run", scenario, "--out", out, "--no-figures", "--no-mcap"],
        capture_output=True,
        text=True,
    )
    if run.returncode == 2 and "cannot be reached" in run.stderr:
        return None
    if run.returncode == 2 and "even with the lane swung wide" in run.stderr:
        return {"status": "refused", "why": run.stderr.strip().splitlines()[0]}
    if run.returncode != 0:
        return {"status": f"error ({run.stderr.strip().splitlines()[-1]})"}
    row = next(csv.DictReader(open(os.path.join(out, "transits.csv"))))
    events = list(csv.DictReader(open(os.path.join(out, "events.csv"))))
    row["bank"] = sum(e["kind"] == "bank_contact" for e in events)
    row["grounding"] = sum(e["kind"] == "grounding" for e in events)
    row["warnings"] = [w for w in run.stderr.splitlines() if w.startswith("warning:")]
    return row


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("fairway")
    p.add_argument("--ship", action="append", required=True, help="NAME:KN, a bundled ship or a ship file, and its speed")
    p.add_argument("--helm", action="append", default=[], help="a [traffic.helm] line, e.g. 'kp = 2.5'")
    p.add_argument("--narrows", default="target/release/narrows")
    p.add_argument("--duration-s", type=float, default=6000.0)
    a = p.parse_args()
    ships = []
    for s in a.ship:
        name, _, kn = s.rpartition(":")
        try:
            ships.append((name, float(kn)))
        except ValueError:
            p.error(f"--ship {s}: give NAME:KN, for example thesis:10")
    nodes, legs = fairway_graph(a.narrows, a.fairway)
    places = ends(nodes, legs)
    total = good = refused = 0
    with tempfile.TemporaryDirectory() as work:
        for ship, kn in ships:
            for origin in places:
                for to in places:
                    if to == origin:
                        continue
                    r = sail(a.narrows, a.fairway, ship, kn, origin, to, a.helm, a.duration_s, work)
                    if r is None:
                        continue
                    if r["status"] == "refused":
                        refused += 1
                        print(f"{ship} {kn} kn {origin} -> {to}: refused ({r['why']})")
                        continue
                    total += 1
                    if "max_off_lane_of_width" not in r:
                        print(f"{ship} {kn} kn {origin} -> {to}: {r['status']}")
                        continue
                    share = float(r["max_off_lane_of_width"])
                    ok = r["status"] == "arrived" and r["bank"] == 0 and r["grounding"] == 0 and share <= 0.25
                    good += ok
                    print(
                        f"{ship} {kn} kn {origin} -> {to}: {r['status']}, bank contacts {r['bank']}, "
                        f"groundings {r['grounding']}, off the lane {float(r['max_cross_track_m']):.0f} m, "
                        f"{share:.2f} of the leg's width{'' if ok else '  <--'}"
                    )
                    for w in r["warnings"]:
                        print(f"    {w}")
    print(
        f"{good} of {total} transits arrived with no bank contact or grounding, within a quarter of each "
        f"leg's width ({refused} routes refused: a bend the ship cannot turn through)"
    )


if __name__ == "__main__":
    main()
