#!/usr/bin/env bash
# How many hosts emulate Table 6.2 Set II's swarms as processes (issue 30): measured here, in
# real time at 32 Hz, per vendor, for swarms of a few sizes (bench-realtime.yaml's arena with
# ROBOTS robots and its 16 depots):
#   - CPU per body process in steady state: every process's CPU (/proc/PID/stat) sampled every
#     0.5 s, its growth from 30% to 90% of the run after discovery, over that time and the bodies
#     (the world's own CPU left out);
#   - memory per body: the median of each robot's and depot's largest proportional set size
#     (Pss: a shared page counted once), sampled every 0.5 s;
#   - discovery: its seconds, and the UDP datagrams the host received from the launch until the
#     world's discovery ended (host-wide: run on a quiet machine), against the processes;
#   - late commands and overruns: the sizes this machine holds.
# Then the plan: Set II's body counts (16 and 256 regions, Table 6.2) times those figures, in
# hosts of CORES cores and RAM_GIB GiB used to 70% and 80%, and discovery datagrams extrapolated
# by the measured power law. Finally one real run as large as this machine takes (Set II at 16
# regions, MPFA_T, 64 robots and 48 depots) against what the plan predicts for it.
# usage: bench/capacity_plan.sh [T_SECONDS] [ROBOTS...]   (defaults 30 and 25 50 100; about 10
#        minutes). Env: VENDORS ("cyclone fast"), CORES (16), RAM_GIB (64).
set -euo pipefail
cd "$(dirname "$0")/.."
python3 - "$@" <<'PY'
import json, math, os, statistics, subprocess, sys, threading, time

T = int(sys.argv[1]) if len(sys.argv) > 1 else 30
sizes = [int(a) for a in sys.argv[2:]] or [25, 50, 100]
vendors = os.environ.get("VENDORS", "cyclone fast").split()
cores, ram_gib = int(os.environ.get("CORES", "16")), float(os.environ.get("RAM_GIB", "64"))
HZ = os.sysconf("SC_CLK_TCK")
domain = [0]

def datagrams():
    with open("/proc/net/snmp") as f:
        rows = [l.split() for l in f if l.startswith("Udp:")]
    return int(rows[1][rows[0].index("InDatagrams")])

def cpu_s(pid):
    try:
        with open("/proc/%s/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / HZ  # utime, stime
    except (OSError, IndexError):
        return None

def pss_kib(pid):
    try:
        with open("/proc/%s/smaps_rollup" % pid) as f:
            for l in f:
                if l.startswith("Pss:"):
                    return int(l.split()[1])
    except OSError:
        pass
    return 0

def sample(d, stop, trace, pss):
    # Every 0.5 s: the time, host datagrams, the bodies' CPU so far (by pid), the world's pid.
    pattern = "swarm-(agent|depot) .*--domain %d " % d
    while not stop.is_set():
        bodies = subprocess.run(["pgrep", "-f", pattern], capture_output=True, text=True).stdout.split()
        world = subprocess.run(["pgrep", "-f", "swarm-world .*--domain %d " % d],
                               capture_output=True, text=True).stdout.split()
        cpu = {p: c for p in bodies if (c := cpu_s(p)) is not None}
        for p in bodies:
            pss[p] = max(pss.get(p, 0), pss_kib(p))
        trace.append((time.monotonic(), datagrams(), cpu, bool(world)))
        stop.wait(0.5)

def launch(scenario, vendor, extra):
    domain[0] = domain[0] % 24 + 1  # fixed ports below the ephemeral range
    d = domain[0]
    stop, trace, pss = threading.Event(), [], {}
    sampler = threading.Thread(target=sample, args=(d, stop, trace, pss))
    t0, dg0 = time.monotonic(), datagrams()
    sampler.start()
    out = subprocess.run(["build/bin/swarm", "launch", scenario, "--vendor", vendor, "--mode",
                          "realtime", "--duration", str(T), "--domain", str(d), "--json",
                          "--ready-timeout", "300"] + extra, capture_output=True, text=True,
                         timeout=1800)
    stop.set(); sampler.join()
    if out.returncode != 0:
        raise RuntimeError(out.stderr.strip()[-400:])
    r = json.loads(out.stdout)
    world_start = next(t for t, _, _, w in trace if w)
    running = world_start + r["discovery_s"]  # the world's clock starts
    before = [s for s in trace if s[0] <= running]
    r["disc_datagrams"] = (before[-1][1] if before else dg0) - dg0
    w0, w1 = running + 0.3 * T, running + 0.9 * T
    a = min(trace, key=lambda s: abs(s[0] - w0)); b = min(trace, key=lambda s: abs(s[0] - w1))
    common = [p for p in a[2] if p in b[2]]
    r["cpu_ms_per_s"] = 1000 * sum(b[2][p] - a[2][p] for p in common) / (b[0] - a[0]) / max(1, len(common))
    r["pss_mib"] = statistics.median(pss.values()) / 1024 if pss else 0
    r["late_pct"] = 100 * r["late_commands"] / max(1, r["commands"])
    return r

rows = {}
print("%-8s %7s %9s %13s %8s %12s %15s %7s %9s" % ("vendor", "robots", "processes", "cpu_ms/s/body",
      "pss_MiB", "discovery_s", "disc_datagrams", "late_%", "overruns"), flush=True)
for v in vendors:
    for n in sizes:
        try:
            r = launch("scenarios/bench-realtime.yaml", v, ["--robots", str(n)])
        except RuntimeError as e:
            print("%-8s %7d failed: %s" % (v, n, e), flush=True); continue
        rows[(v, n)] = r
        print("%-8s %7d %9d %13.1f %8.1f %12.1f %15d %7.2f %9d" % (v, n, r["processes"], r["cpu_ms_per_s"],
              r["pss_mib"], r["discovery_s"], r["disc_datagrams"], r["late_pct"], r["world_overruns"]), flush=True)

# Set II's bodies as its scenarios lay them out (Table 6.2's delivery depots, 48 and 3,840, and
# the zones of every level): robots and depots.
set2 = {16: (64, 69), 256: (1024, 4181)}
print("\nplan: hosts of %d cores used to 70%% and %g GiB to 80%%, from the largest size measured" % (cores, ram_gib))
print("%-8s %8s %7s %10s %8s %6s %16s" % ("vendor", "regions", "bodies", "cpu_cores", "mem_GiB", "hosts", "disc_datagrams"))
for v in vendors:
    got = sorted((n, r) for (vv, n), r in rows.items() if vv == v)
    if not got:
        continue
    big = got[-1][1]
    pts = [(math.log(r["processes"]), math.log(r["disc_datagrams"])) for _, r in got if r["disc_datagrams"] > 0]
    fit = statistics.linear_regression(*zip(*pts)) if len(pts) > 1 else None
    for regions, (robots, depots) in set2.items():
        bodies = robots + depots
        cpu_cores = bodies * big["cpu_ms_per_s"] / 1000
        mem = bodies * big["pss_mib"] / 1024
        hosts = max(math.ceil(cpu_cores / (0.7 * cores)), math.ceil(mem / (0.8 * ram_gib)))
        disc = math.exp(fit.intercept + fit.slope * math.log(bodies + 1)) if fit else float("nan")
        print("%-8s %8d %7d %10.1f %8.1f %6d %16.3g" % (v, regions, bodies, cpu_cores, mem, hosts, disc))
    if fit:
        print("%-8s discovery datagrams grow as processes^%.2f (%d sizes)" % (v, fit.slope, len(pts)))

# The check: Set II at 16 regions as processes on this machine, against the plan's figures.
print("\ncheck: ch6-set2-r16 (MPFA_T, 64 robots and its depots, the world), real time")
for v in vendors:
    got = sorted((n, r) for (vv, n), r in rows.items() if vv == v)
    if not got:
        continue
    big = got[-1][1]
    try:
        r = launch("scenarios/ch6-set2-r16.yaml", v, [])
    except RuntimeError as e:
        print("%-8s failed: %s" % (v, e), flush=True); continue
    print("%-8s %d processes: predicted %.1f ms/s and %.1f MiB a body, measured %.1f and %.1f; "
          "discovery %.1f s, %d datagrams; late %.2f%%, overruns %d" %
          (v, r["processes"], big["cpu_ms_per_s"], big["pss_mib"], r["cpu_ms_per_s"], r["pss_mib"],
           r["discovery_s"], r["disc_datagrams"], r["late_pct"], r["world_overruns"]), flush=True)
PY
