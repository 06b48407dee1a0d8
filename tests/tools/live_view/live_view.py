#!/usr/bin/env python3
"""Tests of wsdf-slamd's live view (daemon/live_view) with real clients: the daemon runs on a recording replayed
on loopback (as tests/tools/hil/hil.py does it), and
  foxglove  Foxglove's own client library (@foxglove/ws-protocol, Node) checks handshake, channels, schemas
            (@foxglove/schemas, ajv) and services (foxglove_client.js);
  page      headless Chromium (selenium + chromedriver) loads http://127.0.0.1:PORT/, waits for poses, presses
            Relocalise, sets a pose by dragging on the map, and saves a screenshot;
  measure   prints the numbers of docs/BENCHMARKS.md ("Live view"): Foxglove vs pose-socket latency, daemon CPU
            with and without a Foxglove client + the page, pose-socket latency with 10 slow clients.

Usage: live_view.py SCENARIO --build BUILD_DIR --source SOURCE_DIR [--artefacts DIR] [--keep]
Exit 0 = pass, 1 = fail, 77 = skipped (Node, npm packages or Chromium missing: the message says which)."""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "hil"))
import hil  # noqa: E402  (Daemon, replay, synthesise, Fail, check)

SKIP = 77
check, Fail = hil.check, hil.Fail


def skip(message):
    print("SKIPPED: " + message)
    return SKIP


def node_ready():
    """None when node and the npm packages (npm ci in tests/tools/live_view) are there, else why not."""
    if not shutil.which("node"):
        return "node is not installed (Debian: apt-get install nodejs npm; scripts/install-deps.sh does it)"
    if not os.path.isdir(os.path.join(HERE, "node_modules", "@foxglove", "ws-protocol")):
        return "the npm packages are missing: run `npm ci` in tests/tools/live_view (scripts/install-deps.sh does it)"
    return None


def import_selenium():
    """Debian's python3-selenium lives in /usr/lib/python3/dist-packages, which another python3 on PATH (pyenv,
    a venv) does not search: add it when the interpreter is Debian's version."""
    try:
        import selenium  # noqa: F401
    except ImportError:
        debian = "/usr/lib/python3/dist-packages"
        if os.path.isdir(os.path.join(debian, "selenium")):
            sys.path.append(debian)


def start_daemon(args, work, name="slamd"):
    daemon = hil.Daemon(args, work, name=name, extra="live_view: {enabled: true, port: 0}\n").start()
    deadline = time.time() + 10
    while time.time() < deadline:
        with open(daemon.log.name) as f:
            found = re.search(r"live view: http://127\.0\.0\.1:(\d+)/", f.read())
        if found:
            daemon.live_port = int(found.group(1))
            return daemon
        time.sleep(0.1)
    daemon.kill()
    raise Fail("the daemon did not log its live-view port: see " + daemon.log.name)


class Replay(threading.Thread):
    """wsdf-replay of the recording in the background (real time at `speed`)."""

    def __init__(self, args, daemon, pcap, candump, speed):
        super().__init__(daemon=True)
        self.command = (args, daemon, pcap, candump, speed)
        self.error = None

    def run(self):
        try:
            hil.replay(*self.command)
        except Exception as e:  # noqa: BLE001 — reported by the scenario
            self.error = e


def recording(args, work, scans=120):
    return hil.synthesise(args, work, 55, scans, "excerpt")


def run_node(arguments, timeout):
    result = subprocess.run(["node", os.path.join(HERE, "foxglove_client.js")] + arguments, capture_output=True,
                            text=True, timeout=timeout)
    print(result.stdout.strip())
    if result.stderr.strip():
        print(result.stderr.strip())
    summary = next((json.loads(line[8:]) for line in result.stdout.splitlines() if line.startswith("SUMMARY ")), None)
    return result.returncode, summary


def scenario_foxglove(args, work):
    why = node_ready()
    if why:
        return skip(why)
    pcap, candump = recording(args, work)
    daemon = start_daemon(args, work)
    try:
        player = Replay(args, daemon, pcap, candump, "2")
        player.start()
        code, _ = run_node(["--url", "ws://127.0.0.1:%d" % daemon.live_port, "--seconds", "60", "--min-poses", "20"],
                           timeout=120)
        player.join(120)
        check(code == 0, "the Foxglove client failed (see above)")
        check(player.error is None, "replay: %s" % player.error)
        st = hil.status(daemon)
        print("live view counters: %s" % json.dumps(st.get("live_view")))
        check(os.path.exists(os.path.join(daemon.state, "foxglove_test.pgm")), "save_map did not write the map")
        check(daemon.stop() == 0, "wsdf-slamd did not exit 0 after SIGTERM")
    finally:
        daemon.kill()
    return 0


def scenario_page(args, work):
    try:
        import_selenium()
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
        from selenium.webdriver.common.action_chains import ActionChains
        from selenium.webdriver.common.by import By
        from selenium.webdriver.support.ui import WebDriverWait
    except ImportError:
        return skip("python3-selenium is not installed (scripts/install-deps.sh installs it)")
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver_path = shutil.which("chromedriver") or "/usr/bin/chromedriver"
    if not chromium or not os.path.exists(driver_path):
        return skip("chromium and chromium-driver are not installed (scripts/install-deps.sh installs them)")
    pcap, candump = recording(args, work)
    daemon = start_daemon(args, work)
    browser = None
    try:
        player = Replay(args, daemon, pcap, candump, "1")
        player.start()
        options = webdriver.ChromeOptions()
        options.binary_location = chromium
        for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1200,800", "--user-data-dir=" + os.path.join(work, "chromium")):
            options.add_argument(flag)
        browser = webdriver.Chrome(service=Service(executable_path=driver_path), options=options)
        browser.get("http://127.0.0.1:%d/" % daemon.live_port)
        wait = WebDriverWait(browser, 60, poll_frequency=0.2)
        text = lambda element_id: browser.find_element(By.ID, element_id).text  # noqa: E731
        wait.until(lambda _: int(text("posecount")) >= 10)
        wait.until(lambda _: text("mapinfo") != "-" and text("state") != "-")
        print("page: %s poses, state %s, score %s, map %s, cpu %s" % (text("posecount"), text("state"), text("score"),
                                                                    text("mapinfo"), text("cpu")))
        os.makedirs(args.artefacts, exist_ok=True)
        browser.save_screenshot(os.path.join(args.artefacts, "live_view_page_tracking.png"))
        browser.find_element(By.ID, "relocalise").click()
        # The daemon's answer, whichever it is (it refuses while no saved map is loaded).
        wait.until(lambda _: text("result").startswith("relocalise: ok") or
                   text("result").startswith("relocalise: failed: relocalis"))
        print("page: " + text("result"))
        canvas = browser.find_element(By.ID, "map")
        ActionChains(browser).move_to_element_with_offset(canvas, 0, 0).click_and_hold() \
            .move_by_offset(60, -30).release().perform()
        wait.until(lambda _: text("result").startswith("set_pose: ok"))
        print("page: " + text("result"))
        poses_before = int(text("posecount"))
        wait.until(lambda _: int(text("posecount")) > poses_before)  # Still updating after set_pose.
        shot = os.path.join(args.artefacts, "live_view_page.png")
        browser.save_screenshot(shot)
        print("page: screenshot " + shot)
        errors = [entry for entry in browser.get_log("browser") if entry.get("level") == "SEVERE"]
        check(not errors, "browser console errors: %s" % errors)
        player.join(120)
        check(daemon.stop() == 0, "wsdf-slamd did not exit 0 after SIGTERM")
    finally:
        if browser:
            browser.quit()
        daemon.kill()
    return 0


def measure_run(args, work, name, pcap, candump, clients):
    """One 1x replay; clients: none, 'view' (a Foxglove client + the page), or 'slow' (10 slow clients)."""
    daemon = start_daemon(args, work, name)
    browser, node = None, None
    try:
        url = "ws://127.0.0.1:%d" % daemon.live_port
        if clients == "view":
            import_selenium()
            from selenium import webdriver
            options = webdriver.ChromeOptions()
            for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--user-data-dir=" + os.path.join(work, name)):
                options.add_argument(flag)
            browser = webdriver.Chrome(options=options)
            browser.get("http://127.0.0.1:%d/" % daemon.live_port)
        summary_path = os.path.join(work, name + ".json")
        node_args = ["--url", url, "--pose-socket", daemon.pose_socket, "--seconds", "75", "--no-services",
                     "--json", summary_path]
        if clients == "none":  # No live-view client at all: the pose socket alone.
            node_args = ["--socket-only", "--pose-socket", daemon.pose_socket, "--seconds", "75", "--json", summary_path]
        if clients == "slow":
            node_args += ["--slow-clients", "10"]
        node = subprocess.Popen(["node", os.path.join(HERE, "foxglove_client.js")] + node_args,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        time.sleep(3)  # The client connected and subscribed; not a correctness wait (this scenario only measures).
        wall0, cpu0 = time.monotonic(), daemon.cpu_seconds()
        hil.replay(args, daemon, pcap, candump, "1")
        wall, cpu = time.monotonic() - wall0, daemon.cpu_seconds() - cpu0
        st = hil.status(daemon)
        out, _ = node.communicate(timeout=120)
        with open(summary_path) as f:
            summary = json.load(f)
        return {"clients": clients, "cpu_percent_of_core": 100 * cpu / wall, "wall_s": wall,
                "foxglove_minus_socket_ms": summary["foxglove_minus_socket_ms"],
                "socket_latency_ms": summary["socket_latency_ms"],
                "daemon_latency_p99_ms": st["latency"]["p99_ms"], "live_view": st.get("live_view")}
    finally:
        if node and node.poll() is None:
            node.kill()
        if browser:
            browser.quit()
        daemon.kill()


def scenario_measure(args, work):
    why = node_ready()
    if why:
        return skip(why)
    pcap, candump = recording(args, work, scans=300)
    results = [measure_run(args, work, "run-" + kind, pcap, candump, kind) for kind in ("none", "view", "slow")]
    for r in results:
        print("MEASURED " + json.dumps(r))
    return 0


SCENARIOS = {"foxglove": scenario_foxglove, "page": scenario_page, "measure": scenario_measure}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scenario", choices=sorted(SCENARIOS))
    parser.add_argument("--build", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--artefacts", default="")
    parser.add_argument("--keep", action="store_true")
    args = parser.parse_args()
    args.build, args.source = os.path.abspath(args.build), os.path.abspath(args.source)
    args.recording = ""
    args.artefacts = os.path.abspath(args.artefacts or os.path.join(args.build, "test-artefacts"))
    work = tempfile.mkdtemp(prefix="wsdf-live-view-" + args.scenario + "-")
    try:
        code = SCENARIOS[args.scenario](args, work) or 0
        if code == 0:
            print("PASS")
        return code
    except Fail as e:
        print("FAIL: %s (work directory %s)" % (e, work))
        args.keep = True
        return 1
    finally:
        if not args.keep:
            subprocess.run(["rm", "-rf", work])


if __name__ == "__main__":
    sys.exit(main())
