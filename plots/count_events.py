#!/usr/bin/env python3
"""Pickups and deliveries in each run's events.log under DIR (a `swarm run --out DIR` folder):
the median of each, and their shares of the resources placed. The chapter 3-4 research code
counts every target picked up as collected, and so do the chapter 3-4 scenarios here
(`metrics.collected: picked_up`); each run's resources_picked_up and resources_collected carry
both counts (docs/RESULTS.md).

Usage: plots/count_events.py DIR [DIR...]"""
import pathlib
import statistics
import sys


def count(log):
    picked = delivered = placed = 0
    for line in log.open():
        words = line.split(maxsplit=2)
        if len(words) < 2:
            continue
        kind = words[1]
        picked += kind == "pickup"
        delivered += kind == "delivery"
        placed += kind == "place"
    return picked, delivered, placed


def main(dirs):
    if not dirs:
        sys.exit(__doc__)
    print("folder,runs,median_picked_up,median_delivered,picked_share,delivered_share")
    for d in dirs:
        logs = sorted(pathlib.Path(d).glob("*/events.log"))
        if not logs:
            sys.exit(f"count_events: no */events.log under {d}")
        runs = [count(log) for log in logs]
        placed = statistics.median(r[2] for r in runs)
        picked = statistics.median(r[0] for r in runs)
        delivered = statistics.median(r[1] for r in runs)
        print(f"{d},{len(runs)},{picked:g},{delivered:g},{picked / placed:.3f},"
              f"{delivered / placed:.3f}")


if __name__ == "__main__":
    main(sys.argv[1:])
