#!/usr/bin/env python3
"""Loads the swarm view in headless Chromium and reads the page's own state (document.body's
data-* attributes) over the DevTools protocol on a pipe (--remote-debugging-pipe: no port, no
library beyond Python's own).

usage: view_probe.py URL OUT_DIR --robots N [--dead-depot J] [--running] [--pheromones]
                    [--busy N] [--lapses N] [--timeout S]
Waits until the page shows N robots (and, with --dead-depot, shows depot J dead), and has shown
frames while the run was not over (--running), pheromone waypoints (--pheromones), N processes
sending and receiving (--busy), N lapses survived on its timeline (--lapses); writes
OUT_DIR/view.png and OUT_DIR/page.json, prints the page's state as JSON with the most it saw
("seen"); exit 0 when every condition held, 1 when one did not in time, 77 when Chromium cannot
start."""
import argparse
import base64
import fcntl
import json
import os
import shutil
import signal
import socket
import urllib.parse
import subprocess
import sys
import tempfile
import time


class Browser:
    def __init__(self, profile):
        exe = shutil.which("chromium") or shutil.which("chromium-browser")
        if not exe:
            print("view_probe: no chromium here (apt-get install chromium)", file=sys.stderr)
            sys.exit(77)
        # Chromium reads commands on its fd 3 and writes replies on its fd 4: the child's ends
        # are moved there after the fork (kept above 4 until then, so that nothing is clobbered).
        to_chrome_r, to_chrome_w = os.pipe()
        from_chrome_r, from_chrome_w = os.pipe()
        high = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (to_chrome_r, to_chrome_w,
                                                              from_chrome_r, from_chrome_w)]
        for fd in (to_chrome_r, to_chrome_w, from_chrome_r, from_chrome_w):
            os.close(fd)
        child_r, self.to_chrome, self.from_chrome, child_w = high

        def into_place():
            os.dup2(child_r, 3)
            os.dup2(child_w, 4)

        self.proc = subprocess.Popen(
            [exe, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--remote-debugging-pipe", "--user-data-dir=" + profile, "--window-size=1300,900",
             "about:blank"],
            pass_fds=(3, 4), preexec_fn=into_place, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL, start_new_session=True)  # its helpers in its own group
        os.close(child_r)
        os.close(child_w)
        self.next_id = 0
        self.buffer = b""

    def call(self, method, params=None, session=None, timeout=20):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.to_chrome, json.dumps(msg).encode() + b"\0")
        end = time.time() + timeout
        while time.time() < end:
            while b"\0" in self.buffer:
                raw, self.buffer = self.buffer.split(b"\0", 1)
                reply = json.loads(raw)
                if reply.get("id") == self.next_id:
                    if "error" in reply:
                        raise RuntimeError(f"{method}: {reply['error']}")
                    return reply["result"]
            chunk = os.read(self.from_chrome, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed its pipe")
            self.buffer += chunk
        raise RuntimeError(f"{method}: no reply in {timeout} s")

    def close(self):
        try:
            self.call("Browser.close", timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass
        try:  # whatever of Chromium's is left: renderers, zygotes
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.proc.wait()


def wait_for_server(url, timeout):
    # Chromium starts first (the slow part); the page is opened once the view listens.
    u = urllib.parse.urlparse(url)
    end = time.time() + timeout
    while time.time() < end:
        try:
            socket.create_connection((u.hostname, u.port), timeout=1).close()
            return True
        except OSError:
            time.sleep(0.05)
    return False


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("url")
    ap.add_argument("out")
    ap.add_argument("--robots", type=int, required=True)
    ap.add_argument("--dead-depot", type=int)
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--running", action="store_true", help="frames seen before the run was over")
    ap.add_argument("--pheromones", action="store_true", help="pheromone waypoints seen")
    ap.add_argument("--busy", type=int, default=0, help="processes seen sending and receiving")
    ap.add_argument("--lapses", type=int, default=0, help="lapses survived on the timeline")
    a = ap.parse_args()
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))  # timeout(1): close Chromium first
    profile = tempfile.mkdtemp(prefix="swarm-view-chromium-")
    try:
        b = Browser(profile)
    except OSError as e:
        shutil.rmtree(profile, ignore_errors=True)
        print(f"view_probe: chromium cannot start: {e}", file=sys.stderr)
        sys.exit(77)
    ok = False
    state = {}
    seen = {"running": False, "pheromones": 0, "busy": 0, "lapses": 0}
    try:
        if not wait_for_server(a.url, a.timeout):
            raise RuntimeError("nothing listens at " + a.url)
        target = b.call("Target.createTarget", {"url": a.url})["targetId"]
        session = b.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        end = time.time() + a.timeout
        while time.time() < end:
            r = b.call("Runtime.evaluate", {"expression": "JSON.stringify(document.body.dataset)",
                                            "returnByValue": True}, session)
            state = json.loads(r["result"].get("value") or "{}")
            shows_robots = int(state.get("robots", 0)) == a.robots and int(state.get("frames", 0)) > 0
            dead = a.dead_depot is None or str(a.dead_depot) in state.get("deadDepots", "").split(",")
            if shows_robots and state.get("finished") == "false":
                seen["running"] = True
            for key in ("pheromones", "busy", "lapses"):
                seen[key] = max(seen[key], int(state.get(key, 0)))
            running = not a.running or seen["running"]
            more = (seen["pheromones"] > 0 or not a.pheromones) and seen["busy"] >= a.busy and \
                seen["lapses"] >= a.lapses
            if shows_robots and dead and running and more:
                ok = True
                break
            time.sleep(0.2)
        shot = b.call("Page.captureScreenshot", {"format": "png"}, session)
        with open(os.path.join(a.out, "view.png"), "wb") as f:
            f.write(base64.b64decode(shot["data"]))
    except RuntimeError as e:
        print(f"view_probe: {e}", file=sys.stderr)
    finally:
        b.close()
        shutil.rmtree(profile, ignore_errors=True)
    state["seen"] = seen
    with open(os.path.join(a.out, "page.json"), "w") as f:
        json.dump(state, f, indent=1)
    print(json.dumps(state))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
