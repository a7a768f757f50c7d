#!/usr/bin/env bash
# Memory per process of a 24-robot swarm (ch. 5 set 1: 24 robots, 4 depots, the world) for each
# vendor, sampled from outside every 0.5 s while it runs in real time: the largest proportional
# set size (Pss, which counts a shared page once over the processes sharing it) and resident set
# size of each process, then the median over robots and over depots. Pss is what caps how many
# robots fit on one machine. Usage (from the repository, after ./setup):
#   bench/memory.sh [BUILD_DIR] [SIM_SECONDS]     (about 1 minute a vendor)
set -euo pipefail
cd "$(dirname "$0")/.."
python3 - "${1:-build}" "${2:-20}" <<'PY'
import os, statistics, subprocess, sys, time
build, seconds = sys.argv[1], sys.argv[2]

def kib(pid, key, file):
    try:
        with open("/proc/%d/%s" % (pid, file)) as f:
            for line in f:
                if line.startswith(key + ":"):
                    return int(line.split()[1])
    except OSError:
        pass
    return 0

def descendants(root):
    kids, frontier = {}, [root]
    while frontier:
        p = frontier.pop()
        try:
            with open("/proc/%d/task/%d/children" % (p, p)) as f:
                for c in map(int, f.read().split()):
                    try:
                        with open("/proc/%d/comm" % c) as g:
                            kids[c] = g.read().strip()
                    except OSError:
                        continue
                    frontier.append(c)
        except OSError:
            pass
    return kids

print("%-8s %-6s %5s %12s %12s" % ("vendor", "role", "n", "Pss_MiB_med", "Rss_MiB_med"))
for d, vendor in enumerate(("cyclone", "fast"), start=21):
    launch = subprocess.Popen([build + "/bin/swarm", "launch", "scenarios/ch5-set1.yaml", "--vendor",
                               vendor, "--mode", "realtime", "--duration", seconds, "--domain",
                               str(d), "--json"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    peak = {}  # pid -> (role, pss, rss)
    while launch.poll() is None:
        for pid, comm in descendants(launch.pid).items():
            role = {"swarm-agent": "robot", "swarm-depot": "depot", "swarm-world": "world"}.get(comm)
            if role is None:
                continue
            pss, rss = kib(pid, "Pss", "smaps_rollup"), kib(pid, "VmRSS", "status")
            _, p0, r0 = peak.get(pid, (role, 0, 0))
            peak[pid] = (role, max(p0, pss), max(r0, rss))
        time.sleep(0.5)
    launch.communicate()
    if launch.returncode != 0:
        print("%-8s failed (exit %d)" % (vendor, launch.returncode))
        continue
    for role in ("robot", "depot", "world"):
        got = [v for v in peak.values() if v[0] == role]
        if got:
            print("%-8s %-6s %5d %12.1f %12.1f" % (vendor, role, len(got),
                  statistics.median(p for _, p, _ in got) / 1024,
                  statistics.median(r for _, _, r in got) / 1024), flush=True)
PY
