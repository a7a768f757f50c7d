#!/usr/bin/env bash
# Lock-step ticks per second of ch. 5 set 1 as processes (24 robots + 4 depots + the world) for
# each vendor mix, with the CPU all processes spent per tick (discovery included: steadier than
# ticks per second on a shared VM), discovery time and memory per process. Usage:
#   bench/launch_bench.sh [SIM_SECONDS] [REPEATS]   (run from the repository; needs ./setup)
# SWARM_SYSCALL_SHORTCUTS=off in the environment runs without transport/dds/fast_syscalls.cpp.
# SECURE_AB=1: each vendor mix runs without and then with --secure (DDS Security), side by side.
# VIEW_AB=1: without and then with --view and headless Chromium drawing it (tests/view_probe.py;
# the browser's own CPU is not in cpu_ms/tick).
# SERVER_AB=1: Fast DDS only, role-scoped discovery and then --discovery server, side by side.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 - "${1:-60}" "${2:-1}" <<'PY'
import json, os, resource, socket, subprocess, sys, tempfile
seconds, repeats = sys.argv[1], int(sys.argv[2])
variants = [[], ["--secure"]] if os.environ.get("SECURE_AB") == "1" else [[]]
if os.environ.get("VIEW_AB") == "1":
    variants = [[], ["--view"]]
mixes = ("cyclone", "fast", "mixed")
if os.environ.get("SERVER_AB") == "1":
    variants, mixes = [[], ["--discovery", "server"]], ("fast",)

def free_port():
    s = socket.socket(); s.bind(("127.0.0.1", 0)); p = s.getsockname()[1]; s.close(); return str(p)
print("%-15s %9s %12s %12s %12s %14s %12s  %s" % ("vendor", "ticks/s", "cpu_ms/tick", "discovery_s",
      "world_MiB", "body_MiB_med", "body_MiB_max", "sha256"))
d = 0
for _ in range(repeats):
    for v, extra in [(v, x) for v in mixes for x in variants]:
        d = d % 24 + 1  # domains up to 24: their fixed ports stay below the ephemeral range
        browser = None
        if extra == ["--view"]:
            extra = ["--view", free_port()]
            shots = tempfile.mkdtemp(prefix="swarm-view-bench-")
            browser = subprocess.Popen(["python3", "tests/view_probe.py", "http://127.0.0.1:%s/" % extra[1],
                                        shots, "--robots", "-1", "--timeout", "1200"],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        out = subprocess.run(["build/bin/swarm", "launch", "scenarios/ch5-set1.yaml", "--vendor", v,
                              "--mode", "lockstep", "--duration", seconds, "--domain", str(d), "--json"] + extra,
                             capture_output=True, text=True, timeout=1200)
        v = " ".join([v] + [x.lstrip("-") for x in extra if not x.isdigit()])  # not --view's port
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        if browser:
            browser.terminate(); browser.wait()
            subprocess.run(["rm", "-rf", shots])
        if out.returncode != 0:
            print("%-15s failed: %s" % (v, out.stderr.strip()[-300:])); continue
        r = json.loads(out.stdout); m = r["memory_mib"]
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        print("%-15s %9.0f %12.2f %12.2f %12.1f %14.1f %12.1f  %s" % (v, r["ticks_per_s"], 1000 * cpu / r["ticks"],
              r["discovery_s"], m["world"], m["body_median"], m["body_max"], r["event_log_sha256"][:16]), flush=True)
run = subprocess.run(["build/bin/swarm", "run", "scenarios/ch5-set1.yaml", "--duration", seconds, "--json", "--quiet"],
                     capture_output=True, text=True, check=True)
print("in-process: " + json.loads(run.stdout)["event_log_sha256"][:16])
PY
