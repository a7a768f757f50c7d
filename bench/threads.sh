#!/usr/bin/env bash
# Where a tick's CPU goes, per role and per thread (issue 31): in lock-step, ch. 5 set 1 as
# processes (24 robots, 4 depots, the world); with ROBOTS, real time at 32 Hz with that many robots
# and 16 depots (scenarios/bench-realtime.yaml). Sampled from /proc twice while it ticks. For each role and
# thread: CPU microseconds per tick per process (schedstat, in ns) and wake-ups per tick per
# process (voluntary context switches: each is a sleep that something had to end). Threads the
# vendor leaves unnamed (Fast DDS 2.9) are told apart by creation order: NAME#k.
#   bench/threads.sh [VENDOR] [WINDOW_S] [ROBOTS]   VENDOR cyclone (default), fast or mixed;
#   WINDOW_S 4; ROBOTS: real time (PAUSE_DAMON as in bench/realtime_scale.sh matters here)
# Run from the repository after a build; about 40 s per vendor in lock-step, discovery + 30 s in
# real time.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 - "${1:-cyclone}" "${2:-4}" "${3:-0}" <<'PY'
import collections, json, os, re, subprocess, sys, time
vendor, window, robots = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
domain = 23  # below the ephemeral range, as every benchmark's
if robots:
    cmd = ["build/bin/swarm", "launch", "scenarios/bench-realtime.yaml", "--robots", str(robots),
           "--vendor", vendor, "--mode", "realtime", "--duration", str(window + 25),
           "--ready-timeout", "600", "--domain", str(domain), "--json"]
else:
    cmd = ["build/bin/swarm", "launch", "scenarios/ch5-set1.yaml", "--vendor", vendor, "--mode",
           "lockstep", "--duration", "900", "--domain", str(domain), "--json"]
run = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
pattern = re.compile(r"swarm-(world|agent|depot) .*--domain %d( |$)" % domain)

def bodies():
    out = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit(): continue
        try: line = open("/proc/%s/cmdline" % pid).read().replace("\0", " ")
        except OSError: continue
        m = pattern.search(line)
        if m: out[int(pid)] = {"world": "world", "agent": "robot", "depot": "depot"}[m.group(1)]
    return out

def sample(procs):
    threads = {}
    for pid, role in procs.items():
        try: tids = sorted(int(t) for t in os.listdir("/proc/%d/task" % pid))
        except OSError: continue
        unnamed = 0
        for tid in tids:
            base = "/proc/%d/task/%d/" % (pid, tid)
            try:
                name = open(base + "comm").read().strip()
                ns = int(open(base + "schedstat").read().split()[0])
                woken = int(re.search(r"voluntary_ctxt_switches:\s+(\d+)", open(base + "status").read()).group(1))
            except (OSError, AttributeError): continue
            if name.startswith("swarm-"):  # unnamed: the main thread, then by creation order
                name = "main" if tid == pid else "%s#%d" % (name, unnamed)
                unnamed += tid != pid
            threads[(pid, tid)] = (role, name, ns, woken)
    return threads

def world_wakes(procs):
    pid = next(p for p, role in procs.items() if role == "world")
    status = open("/proc/%d/task/%d/status" % (pid, pid)).read()
    return int(re.search(r"voluntary_ctxt_switches:\s+(\d+)", status).group(1))

procs = {}
deadline = time.time() + (660 if robots else 120)
while len(procs) < (robots + 17 if robots else 29) and time.time() < deadline:
    time.sleep(0.5); procs = bodies()
if robots:  # running: the real-time world's main thread wakes once a tick, 32 times a second
    steady, last = 0, world_wakes(procs)
    while steady < 2 and time.time() < deadline:
        time.sleep(1); now = world_wakes(procs)
        steady = steady + 1 if 30 <= now - last <= 34 else 0
        last = now
    time.sleep(2)
else:
    time.sleep(4)  # discovery (about 2 s) and the first ticks
a = sample(procs); t0 = time.time()
time.sleep(window)
b = sample(procs); dt = time.time() - t0
out, _ = run.communicate(timeout=1200)
r = json.loads(out)
# lock-step: the run's mean pace, steady once discovered; real time: the wall clock's
ticks = 32 * dt if robots else r["ticks_per_s"] * dt
count = collections.Counter(procs.values())
rows = collections.defaultdict(lambda: [0, 0.0, 0.0])
for key, (role, name, ns, woken) in b.items():
    if key not in a: continue
    row = rows[(role, name)]
    row[0] += 1; row[1] += (ns - a[key][2]) / 1e3; row[2] += woken - a[key][3]
if robots:
    print("# %s real time, %d robots: discovery %.1f s, late commands %d, overruns %d, window %.1f s "
          "(%.0f ticks), %s" % (vendor, robots, r["discovery_s"], r["late_commands"],
                                r["world_overruns"], dt, ticks, dict(count)))
else:
    print("# %s lock-step ch5-set1: %.0f ticks/s over the run, window %.1f s (%.0f ticks), %s" %
          (vendor, r["ticks_per_s"], dt, ticks, dict(count)))
print("%-6s %-22s %8s %14s %14s" % ("role", "thread", "threads", "cpu_us/tick", "wakeups/tick"))
for role in ("world", "depot", "robot"):
    total = [0.0, 0.0]
    for (rl, name), (n, us, woken) in sorted(rows.items(), key=lambda kv: -kv[1][1]):
        if rl != role: continue
        per = count[role] * ticks
        total[0] += us / per; total[1] += woken / per
        if us / per >= 0.5 or woken / per >= 0.05:
            print("%-6s %-22s %8d %14.1f %14.2f" % (role, name, n, us / per, woken / per))
    print("%-6s %-22s %8s %14.1f %14.2f" % (role, "(all threads)", "", total[0], total[1]))
cpu = sum(us for (n, us, woken) in rows.values()) / ticks
print("# all processes: %.0f us of CPU per tick, %.2f cores" % (cpu, cpu * ticks / dt / 1e6))
PY
