#!/usr/bin/python3
"""The dissertation's figure types from a `swarm experiment` folder's runs.csv, as PNG and PDF:

  boxplot.{png,pdf}     notched box plots of the metric, cells grouped (Fig. 5.7)
  per_minute.{png,pdf}  median resources delivered in each minute, per series (Fig. 3.4)
  loglog.{png,pdf}      scaling sets: log2 of the metric against log2 x with each series' fit and,
                        where the dissertation predicts one, the predicted slope (Fig. 6.3)

usage: plot_experiment.py DIR [--predicted SLOPE] [--title TEXT]
Exit 3 when matplotlib is missing (apt-get install python3-matplotlib)."""
import argparse
import csv
import math
import os
import statistics
import sys
from collections import OrderedDict

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, LogLocator, MaxNLocator, NullFormatter, NullLocator
except ImportError:
    print("plot_experiment: no matplotlib for %s (apt-get install python3-matplotlib)" % sys.executable,
          file=sys.stderr)
    sys.exit(3)

# Chapter 6's predictions of the log-log slope of delivery rate against arena area (Table 6.2).
PREDICTED = {"ch6-set1": 0.5, "ch6-set2": 2 / 3, "ch6-set3": 1.0}
METRIC_LABEL = {"collected": "resources collected", "time_to_fraction_s": "time to collect the fraction (s)"}
X_LABEL = {"arena_m2": "arena area (m$^2$)", "robots": "robots", "targets": "targets"}


def read_runs(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit("plot_experiment: %s has no runs" % path)
    return rows


def ordered(values):
    return list(OrderedDict.fromkeys(values))


def metric_name(rows):
    # The metric column is whatever the experiment measured: named by the column it equals.
    def close(a, b):
        try:
            return abs(float(a) - float(b)) <= 1e-3 * max(1.0, abs(float(b)))
        except (TypeError, ValueError):
            return False
    measured = [r for r in rows if r["metric"] not in ("", "nan")]
    if all(close(r["metric"], r.get("time_to_fraction_s")) for r in measured):
        return METRIC_LABEL["time_to_fraction_s"]
    for count, column in (("delivered", "resources_collected"), ("picked up", "resources_picked_up")):
        if measured and all(close(r["metric"], r.get(column)) for r in measured):
            return "%s (%s)" % (METRIC_LABEL["collected"], count)
    return METRIC_LABEL["collected"]


def save(fig, out, name):
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(out, "%s.%s" % (name, ext)), dpi=150, bbox_inches="tight")
    plt.close(fig)


def boxplot(rows, out, title):
    groups, series = ordered(r["group"] for r in rows), ordered(r["series"] for r in rows)
    data = {(r["group"], r["series"]): [] for r in rows}
    for r in rows:
        if r["metric"] not in ("", "nan"):
            data[(r["group"], r["series"])].append(float(r["metric"]))
    fig, ax = plt.subplots(figsize=(max(5, 1.3 * len(groups) * len(series)), 4))
    width = 0.8 / len(series)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, s in enumerate(series):
        pos = [g + (k - (len(series) - 1) / 2) * width for g in range(len(groups))]
        vals = [data.get((g, s), []) for g in groups]
        keep = [(p, v) for p, v in zip(pos, vals) if v]
        if not keep:
            continue
        b = ax.boxplot([v for _, v in keep], positions=[p for p, _ in keep], widths=width * 0.85,
                       notch=True, patch_artist=True, manage_ticks=False,
                       medianprops={"color": "black"})
        for patch in b["boxes"]:
            patch.set_facecolor(colours[k % len(colours)])
            patch.set_alpha(0.6)
        ax.plot([], [], "s", color=colours[k % len(colours)], alpha=0.6, label=s)
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels(groups)
    ax.yaxis.set_major_locator(MaxNLocator(nbins=6, integer=True))
    ax.set_ylabel(metric_name(rows))
    ax.set_title(title)
    ax.grid(axis="y", alpha=0.3)
    # Below the axis, where it cannot cover a box.
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), frameon=False, fontsize=9,
              ncol=min(5, len(series)))
    save(fig, out, "boxplot")


def per_minute(rows, out, title):
    series = ordered(r["series"] for r in rows)
    fig, ax = plt.subplots(figsize=(6, 4))
    for s in series:
        minutes = [list(map(float, r["collected_per_minute"].split())) for r in rows
                   if r["series"] == s and r["collected_per_minute"]]
        if not minutes:
            continue
        n = min(len(m) for m in minutes)
        med = [statistics.median(m[i] for m in minutes) for i in range(n)]
        ax.plot(range(1, n + 1), med, marker="o", markersize=3, label=s)
    ax.set_xlabel("minute")
    ax.set_ylabel("resources delivered in the minute (median)")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", frameon=False, fontsize=9)
    save(fig, out, "per_minute")


def least_squares(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx else 0.0
    return slope, my - slope * mx


def loglog(rows, out, title, predicted, x_label):
    """Log axes in the data's own units: x ticks at the experiment's sizes, y at 1-2-5 steps."""
    series = ordered(r["series"] for r in rows)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    sizes = set()
    for k, s in enumerate(series):
        pts = [(float(r["x"]), float(r["metric"])) for r in rows
               if r["series"] == s and float(r["x"]) > 0 and r["metric"] not in ("", "nan")
               and float(r["metric"]) > 0]
        if len(set(p[0] for p in pts)) < 2:
            continue
        sizes |= set(p[0] for p in pts)
        lx, ly = [math.log2(p[0]) for p in pts], [math.log2(p[1]) for p in pts]
        slope, icpt = least_squares(lx, ly)
        c = colours[k % len(colours)]
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=8, alpha=0.35, color=c)
        lo, hi = min(lx), max(lx)
        ax.plot([2 ** lo, 2 ** hi], [2 ** (icpt + slope * lo), 2 ** (icpt + slope * hi)], color=c,
                label="%s: slope %.2f" % (s, slope))
        if predicted is not None and k == 0:  # through the first series' centre of mass
            mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
            ax.plot([2 ** lo, 2 ** hi], [2 ** (my + predicted * (lo - mx)), 2 ** (my + predicted * (hi - mx))],
                    "--", color="grey", label="predicted slope %.2f" % predicted)
    if not sizes:
        plt.close(fig)
        return False
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xticks(sorted(sizes))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: "%g" % v))
    ax.xaxis.set_minor_locator(NullLocator())
    lo_y, hi_y = ax.get_ylim()
    narrow = math.log10(hi_y / lo_y) < 1  # less than a decade: 1-2-5 would leave two ticks
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=range(1, 10) if narrow else (1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: "{:,.0f}".format(v) if v >= 1 else "%g" % v))
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel(x_label + " (log scale)")
    ax.set_ylabel(metric_name(rows) + " (log scale)")
    ax.set_title(title)
    ax.grid(alpha=0.3, which="major")
    ax.legend(loc="best", frameon=False, fontsize=9)
    save(fig, out, "loglog")
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", help="a swarm experiment --out folder (its runs.csv)")
    ap.add_argument("--runs", help="the runs.csv (default DIR/runs.csv)")
    ap.add_argument("--predicted", type=float, help="predicted log-log slope (default: ch. 6's)")
    ap.add_argument("--title", help="title (default: the experiment's name)")
    ap.add_argument("--x-label", help="scaling axis label (default from the experiment)")
    a = ap.parse_args()
    rows = read_runs(a.runs or os.path.join(a.dir, "runs.csv"))
    name = rows[0]["experiment"]
    title = a.title or name
    predicted = a.predicted if a.predicted is not None else PREDICTED.get(name)
    os.makedirs(a.dir, exist_ok=True)
    boxplot(rows, a.dir, title)
    per_minute(rows, a.dir, title)
    label = a.x_label or ("arena area (m$^2$)" if name.startswith(("ch6", "ch5-set2")) else "robots"
                          if "scalability" in name else "targets" if "adaptation" in name else "x")
    scaling = len(set(r["x"] for r in rows)) > 1 and loglog(rows, a.dir, title, predicted, label)
    print("plot_experiment: %s: boxplot, per_minute%s (.png, .pdf)" % (a.dir, ", loglog" if scaling else ""))


if __name__ == "__main__":
    main()
