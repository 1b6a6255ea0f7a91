#!/usr/bin/env python3
"""Faults from outside a running `stringnet run` (docs/outputs.md "Faults").

  run_faults_test.py --stringnet EXE --scenario FIXTURE --out DIR CASE

CASE is one of
  signals  SIGINT and SIGTERM: exit 130 / 143, one line, summary outcome "interrupted" with the
           time reached, every log complete (whole lines), no temporary folder left; SIGINT
           while ffmpeg encodes the video stops ffmpeg at once, exit 130, no video.mp4
  kill9    kill -9 during a rerun: the folder still holds the previous run, whole; the ffmpeg of
           a rendering run dies with it
  tmpfs    a run into a 64 KiB tmpfs: exit 1 naming the file and "No space left on device", no
           crash; needs root and mount (else exit 77: skipped)
Exit 0 when every check holds, 1 otherwise, 77 (skipped) when nothing failed but the case or a
part of it cannot run here (the ffmpeg parts of signals and kill9 without ffmpeg or OSMesa).
"""
import argparse
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SKIP = 77
# Plain controllers, attackers so slow (v̄ = sqrt(u_max / C_D) = 0.03 m/s) that no outcome is
# decided for hours of simulated time: a run that only ends by a signal.
LONG = ["--controllers", "plain", "--set", "attackers.u_max=0.0002", "--t-max", "100000"]
failures = []
skipped = []  # parts that cannot run here: the case exits 77 when nothing failed


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def start(args, out, extra=()):
    cmd = [args.stringnet, "run", args.scenario, "--out", out, *LONG, *extra]
    return subprocess.Popen(cmd, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True)


def wait_for(pred, seconds=20.0):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if pred():
            return True
        time.sleep(0.05)
    return False


def temporaries(out):
    return [n for n in os.listdir(out) if n.startswith(".run-")]


def logs_complete(out):
    """Every log ends with a whole line; trajectory rows have all 11 fields; events parse."""
    for name in ("trajectory.csv", "strings.csv", "events.jsonl"):
        with open(os.path.join(out, name), "rb") as f:
            data = f.read()
        if data and not data.endswith(b"\n"):
            return False
    with open(os.path.join(out, "trajectory.csv")) as f:
        if any(len(row) != 11 for row in csv.reader(f)):
            return False
    with open(os.path.join(out, "events.jsonl")) as f:
        for line in f:
            json.loads(line)
    return True


def case_signals(args):
    case_video_signal(args)
    for sig, status in ((signal.SIGINT, 130), (signal.SIGTERM, 143)):
        out = os.path.join(args.out, sig.name)
        shutil.rmtree(out, ignore_errors=True)
        p = start(args, out, ["--quiet"])
        # Running, with logs on disk in its temporary folder.
        check(wait_for(lambda: os.path.isdir(out) and temporaries(out)), f"{sig.name}: started")
        time.sleep(0.5)
        p.send_signal(sig)
        _, err = p.communicate(timeout=30)
        check(p.returncode == status, f"{sig.name}: exit {p.returncode}, expected {status}")
        lines = err.strip().splitlines()
        check(len(lines) == 1 and "interrupted by " + sig.name in err, f"{sig.name}: {err!r}")
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        check(s["outcome"] == "interrupted", f"{sig.name}: outcome {s['outcome']}")
        check(0 < s["sim_time_s"] < 100000, f"{sig.name}: sim_time_s {s['sim_time_s']}")
        check(logs_complete(out), f"{sig.name}: logs complete")
        with open(os.path.join(out, "trajectory.csv")) as f:
            last_t = float(list(csv.reader(f))[-1][0])
        check(abs(last_t - s["sim_time_s"]) < 1e-3, f"{sig.name}: last logged t {last_t}")
        check(os.path.exists(os.path.join(out, "manifest.json")), f"{sig.name}: manifest")
        check(not temporaries(out), f"{sig.name}: temporaries {temporaries(out)}")


def ffmpeg_children(pid):
    kids = []
    for task in os.listdir(f"/proc/{pid}/task"):
        with open(f"/proc/{pid}/task/{task}/children") as f:
            kids += [int(k) for k in f.read().split()]
    names = {}
    for k in kids:
        try:
            with open(f"/proc/{k}/comm") as f:
                names[k] = f.read().strip()
        except FileNotFoundError:
            pass
    return [k for k, n in names.items() if n == "ffmpeg"]


def ffmpeg_alive(pids):
    return any(os.path.exists(f"/proc/{k}") and open(f"/proc/{k}/stat").read().split()[2] != "Z"
               for k in pids)


def start_video_run(args, out):
    """A rendering run (1801 frames, about 4 s of encoding here) and the ffmpeg it starts, or
    None when that part cannot run here (no ffmpeg on PATH, or a build without OSMesa: the case
    is then reported as skipped) or no ffmpeg was seen (a failure)."""
    if not shutil.which("ffmpeg"):
        skipped.append("no ffmpeg on PATH: the ffmpeg part is not checked")
        return None
    shutil.rmtree(out, ignore_errors=True)
    cmd = [args.stringnet, "run", args.scenario, "--out", out, "--quiet", "--controllers", "plain",
           "--t-max", "60", "--render", "--fps", "30", "--width", "640", "--height", "360"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    found = []

    def ended_or_seen():
        if p.poll() is not None:
            return True
        found.extend(ffmpeg_children(p.pid))
        return bool(found)

    if wait_for(ended_or_seen, 120) and found:
        return p, found
    _, err = p.communicate()
    try:
        with open(os.path.join(out, "summary.json")) as f:
            frames = json.load(f)["render"]["frames"]
    except (OSError, ValueError, KeyError):
        frames = None
    if p.returncode == 0 and frames == 0:
        skipped.append("built without OSMesa (no frames): the ffmpeg part is not checked")
    else:
        check(False, f"video: no ffmpeg was seen (exit {p.returncode}, frames {frames}, {err!r})")
    return None


def case_video_signal(args):
    """SIGINT while ffmpeg encodes: ffmpeg stopped at once, no video, exit 130."""
    out = os.path.join(args.out, "video_sigint")
    started = start_video_run(args, out)
    if not started:
        return
    p, found = started
    p.send_signal(signal.SIGINT)
    check(wait_for(lambda: not ffmpeg_alive(found), 1.0), "video SIGINT: ffmpeg stopped")
    _, err = p.communicate(timeout=30)
    check(p.returncode == 130, f"video SIGINT: exit {p.returncode} ({err!r})")
    check(not os.path.exists(os.path.join(out, "video.mp4")), "video SIGINT: no video.mp4")
    check(not os.path.exists(os.path.join(out, "video.mp4.tmp")), "video SIGINT: no video tmp")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    check(s["render"]["video"] == "", "video SIGINT: summary render.video empty")
    check(logs_complete(out) and not temporaries(out), "video SIGINT: complete, no temporaries")


def case_kill9(args):
    out = os.path.join(args.out, "kill9")
    shutil.rmtree(out, ignore_errors=True)
    short = [args.stringnet, "run", args.scenario, "--out", out, "--quiet", "--controllers",
             "plain", "--t-max", "2"]
    check(subprocess.run(short).returncode == 0, "kill9: the first run")
    before = {n: open(os.path.join(out, n), "rb").read()
              for n in ("summary.json", "manifest.json", "trajectory.csv", "events.jsonl")}
    p = start(args, out, ["--quiet"])
    check(wait_for(lambda: temporaries(out)), "kill9: rerun started")
    time.sleep(0.5)
    p.kill()
    p.wait()
    after = {n: open(os.path.join(out, n), "rb").read() for n in before}
    check(after == before, "kill9: the previous run's files are unchanged")
    check(logs_complete(out), "kill9: logs complete")
    # The next run into the folder removes the killed run's temporary folder.
    check(subprocess.run(short).returncode == 0 and not temporaries(out), "kill9: cleaned up")

    # kill -9 while ffmpeg encodes: ffmpeg must die with its parent (PR_SET_PDEATHSIG).
    started = start_video_run(args, os.path.join(args.out, "kill9_video"))
    if not started:
        return
    p, found = started
    p.kill()
    p.wait()
    # An orphaned ffmpeg would still be encoding 1 s later.
    check(wait_for(lambda: not ffmpeg_alive(found), 1.0),
          f"kill9: ffmpeg {found} still running after its parent was killed")


def case_tmpfs(args):
    if os.geteuid() != 0:
        print("skipped: not root, cannot mount a tmpfs")
        return SKIP
    mnt = tempfile.mkdtemp(prefix="stringnet-tmpfs-")
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", mnt]).returncode != 0:
        os.rmdir(mnt)
        print("skipped: mount -t tmpfs failed")
        return SKIP
    try:
        out = os.path.join(mnt, "run")
        r = subprocess.run([args.stringnet, "run", args.scenario, "--out", out, "--quiet",
                            "--controllers", "plain", "--t-max", "60", "--log-every", "1"],
                           capture_output=True, text=True, timeout=120)
        check(r.returncode == 1, f"tmpfs: exit {r.returncode}, expected 1 ({r.stderr!r})")
        named = any(out + "/" in r.stderr and n in r.stderr
                    for n in ("trajectory.csv", "strings.csv", "events.jsonl", ".json"))
        check("No space left on device" in r.stderr and named, f"tmpfs: message {r.stderr!r}")
        check("internal error" not in r.stderr, "tmpfs: no internal error")
        check(not os.path.exists(os.path.join(out, "summary.json")), "tmpfs: no summary")
        check(not temporaries(out), "tmpfs: temporaries removed")
    finally:
        subprocess.run(["umount", mnt])
        os.rmdir(mnt)
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--stringnet", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("case", choices=["signals", "kill9", "tmpfs"])
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rc = {"signals": case_signals, "kill9": case_kill9, "tmpfs": case_tmpfs}[args.case](args)
    if failures:
        print(f"{len(failures)} failures")
        return 1
    if rc == SKIP or skipped:
        for why in skipped:
            print("skipped:", why)
        return SKIP
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
