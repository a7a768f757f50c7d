#!/usr/bin/env bash
# How many hosts emulate Table 6.2 Set II's swarms as processes (issue 30): measured here, in
# real time at 32 Hz, per vendor, for swarms of a few sizes (bench-realtime.yaml's arena with
# ROBOTS robots and DEPOTS depots; more than one depot count, so that discovery can be fitted
# against hubs x processes and not against processes alone):
#   - CPU per body process in steady state, robots and depots apart: each process's CPU
#     (/proc/PID/stat) sampled every 0.5 s, its growth from 30% to 90% of the run after
#     discovery (the world's own CPU left out);
#   - memory per body, robots and depots apart: the median of each one's largest proportional
#     set size (Pss: a shared page counted once), sampled every 0.5 s;
#   - discovery: its seconds, and the UDP datagrams the host received from the launch until the
#     world's discovery ended (host-wide: run on a quiet machine), against the pairs that meet
#     (every hub, the world and the depots, meets every process; robots meet no robot);
#   - late commands and overruns: the sizes this machine holds.
# Then a model per vendor from those rows (datagrams as a power of the pairs; a hub's Pss linear
# in the processes it knows; each role's CPU), the plan for Set II's swarms (16 and 256 regions)
# in hosts of CORES cores and RAM_GIB GiB used to 70% and 80%, and a check of the model on a run
# it was not fitted to: Set II at 16 regions (MPFA_T, 64 robots, 69 depots, 134 processes).
# usage: bench/capacity_plan.sh [T_SECONDS] [ROBOTSxDEPOTS...]   (defaults 30 and 25x16 50x16
#        100x16 50x4 50x48; about 15 minutes). Env: VENDORS ("cyclone fast"), CORES (16),
#        RAM_GIB (64).
set -euo pipefail
cd "$(dirname "$0")/.."
python3 - "$@" <<'PY'
import json, math, os, statistics, subprocess, sys, threading, time

T = int(sys.argv[1]) if len(sys.argv) > 1 else 30
sizes = [tuple(int(x) for x in a.split("x")) for a in sys.argv[2:]] or [(25, 16), (50, 16), (100, 16), (50, 4), (50, 48)]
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
    # Every 0.5 s: the time, host datagrams, each body's CPU so far (by pid and role), the world.
    def pids(exe):
        return subprocess.run(["pgrep", "-f", "%s .*--domain %d " % (exe, d)], capture_output=True,
                              text=True).stdout.split()
    while not stop.is_set():
        roles = {p: "robot" for p in pids("swarm-agent")}
        roles.update({p: "depot" for p in pids("swarm-depot")})
        cpu = {p: (roles[p], c) for p in roles if (c := cpu_s(p)) is not None}
        for p, role in roles.items():
            pss[p] = (role, max(pss.get(p, (role, 0))[1], pss_kib(p)))
        trace.append((time.monotonic(), datagrams(), cpu, bool(pids("swarm-world"))))
        stop.wait(0.5)

def pairs(hubs, processes):
    # Participants that discover each other: every hub meets every process, robots meet no robot.
    return hubs * (processes - 1) - hubs * (hubs - 1) // 2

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
    r["hubs"] = r["depots"] + 1
    r["pairs"] = pairs(r["hubs"], r["processes"])
    w0, w1 = running + 0.3 * T, running + 0.9 * T
    a = min(trace, key=lambda s: abs(s[0] - w0)); b = min(trace, key=lambda s: abs(s[0] - w1))
    for role in ("robot", "depot"):
        common = [p for p in a[2] if p in b[2] and a[2][p][0] == role]
        r[role + "_cpu"] = 1000 * sum(b[2][p][1] - a[2][p][1] for p in common) / (b[0] - a[0]) / max(1, len(common))
        got = [k for rr, k in pss.values() if rr == role]
        r[role + "_pss"] = statistics.median(got) / 1024 if got else 0
    bodies = r["robots"] + r["depots"]
    r["cpu_ms_per_s"] = (r["robots"] * r["robot_cpu"] + r["depots"] * r["depot_cpu"]) / bodies
    r["pss_mib"] = (r["robots"] * r["robot_pss"] + r["depots"] * r["depot_pss"]) / bodies
    r["late_pct"] = 100 * r["late_commands"] / max(1, r["commands"])
    return r

HEAD = "%-8s %7s %6s %9s %7s %14s %14s %12s %15s %7s %9s"
ROW = "%-8s %7d %6d %9d %7d %7.1f /%5.1f %7.1f /%5.1f %12.1f %15d %7.2f %9d"
def show(v, r):
    print(ROW % (v, r["robots"], r["depots"], r["processes"], r["pairs"], r["robot_cpu"],
                 r["depot_cpu"], r["robot_pss"], r["depot_pss"], r["discovery_s"],
                 r["disc_datagrams"], r["late_pct"], r["world_overruns"]), flush=True)

rows = {}
print(HEAD % ("vendor", "robots", "depots", "processes", "pairs", "cpu ms/s r/d", "Pss MiB r/d",
              "discovery_s", "disc_datagrams", "late_%", "overruns"), flush=True)
for v in vendors:
    for n, dep in sizes:
        try:
            r = launch("scenarios/bench-realtime.yaml", v, ["--robots", str(n), "--depots", str(dep)])
        except RuntimeError as e:
            print("%-8s %7d %6d failed: %s" % (v, n, dep, e), flush=True); continue
        rows[(v, n, dep)] = r
        show(v, r)

# The model, per vendor, from the bench-realtime rows alone (the check below is held out):
#   discovery datagrams = e^a pairs^b (log-log least squares; the rows hold more than one hub
#   count, so pairs are not just processes); a hub's Pss = p0 + p1 processes (it holds a proxy of
#   every participant it met); a robot's Pss and each role's CPU: their medians over the rows.
def model(v):
    got = [r for (vv, _, _), r in rows.items() if vv == v]
    if len(got) < 2:
        return None
    lx = [math.log(r["pairs"]) for r in got]; ly = [math.log(max(1, r["disc_datagrams"])) for r in got]
    fit = statistics.linear_regression(lx, ly)
    mean = statistics.fmean(ly)
    r2 = 1 - sum((y - fit.intercept - fit.slope * x) ** 2 for x, y in zip(lx, ly)) / max(1e-12, sum((y - mean) ** 2 for y in ly))
    hub = statistics.linear_regression([r["processes"] for r in got], [r["depot_pss"] for r in got])
    med = lambda k: statistics.median(r[k] for r in got)
    return {"fit": fit, "r2": r2, "hub": hub, "robot_pss": med("robot_pss"),
            "robot_cpu": med("robot_cpu"), "depot_cpu": med("depot_cpu"), "rows": len(got)}

def predict(m, robots, depots):
    processes = robots + depots + 1
    hub_pss = m["hub"].intercept + m["hub"].slope * processes
    p = pairs(depots + 1, processes)
    return {"cpu_cores": (robots * m["robot_cpu"] + depots * m["depot_cpu"]) / 1000,
            "mem_gib": (robots * m["robot_pss"] + depots * hub_pss) / 1024,
            "hub_pss": hub_pss, "pairs": p,
            "datagrams": math.exp(m["fit"].intercept + m["fit"].slope * math.log(p))}

# Set II's bodies as its scenarios lay them out (Table 6.2's delivery depots, 48 and 3,840, and
# the zones of every level): robots and depots.
set2 = {16: (64, 69), 256: (1024, 4181)}
models = {v: m for v in vendors if (m := model(v))}
print("\nmodel, from the rows above:")
for v, m in models.items():
    print("%-8s discovery datagrams = %.3g x pairs^%.2f (r^2 %.3f, %d rows); a hub's Pss = %.2f + %.4f"
          " x processes MiB; a robot's %.1f MiB; CPU %.1f ms/s a robot, %.1f a depot" %
          (v, math.exp(m["fit"].intercept), m["fit"].slope, m["r2"], m["rows"], m["hub"].intercept,
           m["hub"].slope, m["robot_pss"], m["robot_cpu"], m["depot_cpu"]))
print("\nplan: hosts of %d cores used to 70%% and %g GiB to 80%%" % (cores, ram_gib))
print("%-8s %8s %7s %10s %11s %8s %6s %12s %16s" % ("vendor", "regions", "bodies", "cpu_cores",
      "hub_Pss_MiB", "mem_GiB", "hosts", "pairs", "disc_datagrams"))
for v, m in models.items():
    for regions, (robots, depots) in set2.items():
        p = predict(m, robots, depots)
        hosts = max(math.ceil(p["cpu_cores"] / (0.7 * cores)), math.ceil(p["mem_gib"] / (0.8 * ram_gib)))
        print("%-8s %8d %7d %10.1f %11.1f %8.1f %6d %12d %16.3g" % (v, regions, robots + depots,
              p["cpu_cores"], p["hub_pss"], p["mem_gib"], hosts, p["pairs"], p["datagrams"]))

# The check: Set II at 16 regions as processes on this machine, against the plan's 16-region row.
print("\ncheck: ch6-set2-r16 (MPFA_T, 64 robots and its depots, the world), real time, held out")
for v, m in models.items():
    try:
        r = launch("scenarios/ch6-set2-r16.yaml", v, [])
    except RuntimeError as e:
        print("%-8s failed: %s" % (v, e), flush=True); continue
    show(v, r)
    p = predict(m, r["robots"], r["depots"])
    mem = (r["robots"] * r["robot_pss"] + r["depots"] * r["depot_pss"]) / 1024
    cpu = (r["robots"] * r["robot_cpu"] + r["depots"] * r["depot_cpu"]) / 1000
    print("%-8s planned / measured: CPU %.2f / %.2f cores, memory %.2f / %.2f GiB (a hub %.1f / %.1f"
          " MiB), discovery %.3g / %d datagrams; late %.2f%%" % (v, p["cpu_cores"], cpu, p["mem_gib"],
          mem, p["hub_pss"], r["depot_pss"], p["datagrams"], r["disc_datagrams"], r["late_pct"]), flush=True)
PY
