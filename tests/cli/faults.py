#!/usr/bin/env python3
"""Faults a hostile but realistic user meets: bad command lines, a second run
into one output directory, --overwrite, a full disk, SIGINT/SIGTERM, JSON
that must parse. Each check prints what it measured; exit 1 on a failure.

usage: faults.py POREPH WORKDIR TEST
TEST is one of: options, directory, disk, signals, json.
"""
import glob
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import time

import h5py

EXE, WORK, TEST = sys.argv[1], sys.argv[2], sys.argv[3]
HERE = os.path.dirname(os.path.abspath(__file__))
SMOKE = os.path.join(HERE, "..", "..", "cases", "smoke.toml")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
failures = 0


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures += 1


def run(args, **kw):
    return subprocess.run([EXE] + args, capture_output=True, text=True, **kw)


def long_run(out, extra=()):
    """A marching run that lasts minutes unless stopped."""
    return subprocess.Popen([EXE, "run", SMOKE, "-o", out, "-q", "--set", "run.end_time=1000",
                             "--set", "output.snapshot_interval=1e6"] + list(extra),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for(path, seconds=60):
    end = time.time() + seconds
    while time.time() < end and not os.path.exists(path):
        time.sleep(0.1)
    return os.path.exists(path)


def one_line(stderr):
    return len([l for l in stderr.splitlines() if l.strip()]) == 1


def options():
    p = run(["run", SMOKE, "--overwrte"])
    check(p.returncode == 2 and "--overwrite" in p.stderr and one_line(p.stderr),
          f"misspelt option: exit {p.returncode}, {p.stderr.strip()!r}")
    p = run(["run", SMOKE, SMOKE])
    check(p.returncode == 2 and one_line(p.stderr), f"a second case file: exit {p.returncode}, {p.stderr.strip()!r}")
    p = run(["frobnicate"])
    check(p.returncode == 2 and one_line(p.stderr), f"unknown command: exit {p.returncode}, {p.stderr.strip()!r}")
    for bad in ["--kokkos-threads=0", "--kokkos-num-threads=-3", "--kokkos-num-threads=two"]:
        p = run(["run", SMOKE, "-o", os.path.join(WORK, "threads"), "--overwrite", bad])
        check(p.returncode == 2 and "thread count" in p.stderr and one_line(p.stderr),
              f"{bad}: exit {p.returncode}, {p.stderr.strip()!r}")
    p = run(["run", SMOKE, "--kokkos-device-id=abc"])
    check(p.returncode == 2 and one_line(p.stderr), f"--kokkos-device-id=abc: exit {p.returncode}, {p.stderr.strip()!r}")
    p = run(["run", SMOKE, "--kokkos-thread=2"])
    check(p.returncode == 2 and "--kokkos-threads" in p.stderr and one_line(p.stderr),
          f"misspelt Kokkos option: exit {p.returncode}, {p.stderr.strip()!r}")
    # The documented spelling works on this Kokkos, whichever it knows.
    p = run(["run", SMOKE, "-o", os.path.join(WORK, "threads"), "--overwrite", "-q", "--set", "run.max_steps=5",
             "--kokkos-num-threads=1"], env=dict(os.environ, OMP_NUM_THREADS="2"))
    backend = json.load(open(os.path.join(WORK, "threads", "result.json")))["backend"]
    check(p.returncode == 0 and "concurrency 1)" in backend, f"--kokkos-num-threads=1 binds: {backend}")
    p = run(["permeability", SMOKE, "--forces", "0,9.8", "-o", os.path.join(WORK, "forces0")])
    check(p.returncode == 2 and "--forces" in p.stderr and not os.path.exists(os.path.join(WORK, "forces0")),
          f"--forces 0: refused before any run, exit {p.returncode}")
    p = run(["convergence", SMOKE, "--per-diameter", "8,8", "-o", os.path.join(WORK, "dup")])
    check(p.returncode == 2 and "twice" in p.stderr and not os.path.exists(os.path.join(WORK, "dup")),
          f"--per-diameter 8,8: refused before any run, exit {p.returncode}")


def directory():
    out = os.path.join(WORK, "shared")
    # Two runs into one directory at once: the second is refused, the first
    # is left alone.
    a = long_run(out)
    ok = wait_for(os.path.join(out, "timeseries.csv.part"))
    b = run(["run", SMOKE, "-o", out, "--overwrite", "-q", "--set", "run.max_steps=5"])
    check(ok and b.returncode == 2 and "in use" in b.stderr and one_line(b.stderr),
          f"second run into a busy directory: exit {b.returncode}, {b.stderr.strip()!r}")
    a.send_signal(signal.SIGINT)
    a.wait(60)
    r = json.load(open(os.path.join(out, "result.json")))
    check(r["status"] == "interrupted", "the first run kept its directory: its own result.json")

    # --overwrite: the earlier files are gone before the new run writes.
    stale = os.path.join(out, "snapshot_000099.h5")
    open(stale, "w").write("stale")
    p = run(["run", SMOKE, "-o", out, "--overwrite", "-q", "--set", "run.max_steps=5"])
    check(p.returncode == 0 and not os.path.exists(stale), "--overwrite removed the earlier run's stale file")
    p = run(["run", SMOKE, "-o", out, "-q", "--set", "run.max_steps=5"])
    check(p.returncode == 2 and "not empty" in p.stderr, "without --overwrite a used directory is refused")

    # A directory poresph did not make is never emptied.
    foreign = os.path.join(WORK, "foreign")
    os.makedirs(foreign, exist_ok=True)
    keep = os.path.join(foreign, "thesis.tex")
    open(keep, "w").write("precious")
    p = run(["run", SMOKE, "-o", foreign, "--overwrite", "-q", "--set", "run.max_steps=5"])
    check(p.returncode == 2 and os.path.exists(keep) and not os.path.exists(os.path.join(foreign, ".poresph")),
          f"--overwrite on a foreign directory: exit {p.returncode}, its file kept: {p.stderr.strip()!r}")


def disk():
    # A file-size limit with SIGXFSZ ignored fails writes as a full disk does:
    # at 20 kB the first snapshot fails, at 100 kB the time series does.
    for size in (20000, 100000):
        out = os.path.join(WORK, f"full{size}")

        def limit():
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (size, size))

        p = subprocess.run([EXE, "run", SMOKE, "-o", out, "-q", "--set", "run.end_time=5",
                            "--set", "output.snapshot_interval=0.01", "--set", "output.sample_interval=1e-4"],
                           capture_output=True, text=True, preexec_fn=limit)
        check(p.returncode == 4 and one_line(p.stderr) and "write failed" in p.stderr,
              f"file-size limit {size} B: exit {p.returncode}, {p.stderr.strip()!r}")
        snapshots = glob.glob(os.path.join(out, "*.h5"))
        bad = []
        for h5 in snapshots:
            try:
                with h5py.File(h5, "r") as f:
                    f["position"][...]
            except Exception as e:  # noqa: BLE001 - any failure to read is a truncated file
                bad.append(f"{os.path.basename(h5)}: {e}")
        check(not bad, f"every final-named snapshot reads back ({len(snapshots)} of them)"
              + (": " + "; ".join(bad) if bad else ""))
        finals = [os.path.basename(f) for f in glob.glob(os.path.join(out, "*"))]
        for name in ["timeseries.csv", "result.json"]:
            check(name not in finals, f"no {name} under its final name after the failure")


def signals():
    for sig, code in [(signal.SIGINT, 130), (signal.SIGTERM, 143)]:
        out = os.path.join(WORK, f"signal{code}")
        p = long_run(out, ["--overwrite"])
        wait_for(os.path.join(out, "timeseries.csv.part"))
        time.sleep(1.0)
        p.send_signal(sig)
        _, err = p.communicate(timeout=60)
        r = json.load(open(os.path.join(out, "result.json")))
        rows = open(os.path.join(out, "timeseries.csv")).read().splitlines()
        check(p.returncode == code and r["status"] == "interrupted" and len(rows) > 1 and one_line(err),
              f"{sig.name}: exit {p.returncode}, status {r['status']}, {len(rows) - 1} time-series rows, "
              f"{err.strip()!r}")
    # The steady solver stops between iterations the same way.
    out = os.path.join(WORK, "signal_steady")
    p = subprocess.Popen([EXE, "run", os.path.join(HERE, "..", "..", "cases", "sphere-3d-c0.393.toml"), "-o", out,
                          "--overwrite", "-q", "--set", "run.solver=steady", "--set", "numerics.particles=fixed"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for(os.path.join(out, "timeseries.csv.part"))
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    r = json.load(open(os.path.join(out, "result.json")))
    check(p.returncode == 130 and r["status"] == "interrupted" and "permeability" not in r,
          f"steady solver, SIGINT: exit {p.returncode}, status {r['status']}, no k reported")


def json_files():
    scene = os.path.join(WORK, 'q"uote.toml')
    text = open(SMOKE).read().replace('name = "smoke"', 'name = "a \\"quoted\\" name\\\\"')
    open(scene, "w").write(text)
    out = os.path.join(WORK, "json")
    p = run(["run", scene, "-o", out, "--overwrite", "-q", "--set", "run.max_steps=5"])
    r = json.load(open(os.path.join(out, "result.json")))
    check(p.returncode == 0 and r["scene"]["name"] == 'a "quoted" name\\' and r["scene"]["file"] == scene,
          "result.json escapes quotes and backslashes")
    # Five steps are no steady state: the k is reported with a warning.
    check("not a converged answer" in r.get("warning", "") and "warning:" in p.stdout,
          "a run ended before any steady state says its k is not converged")
    # Undefined quantities (no forcing: no throat, no grain gap) are null,
    # never nan or inf, and every JSON file parses.
    out = os.path.join(WORK, "undefined")
    p = run(["run", os.path.join(HERE, "..", "..", "cases", "taylor-green-2d.toml"), "-o", out, "--overwrite", "-q",
             "--set", "run.max_steps=5"])
    text = open(os.path.join(out, "result.json")).read()
    r = json.loads(text)
    check(p.returncode == 0 and r["geometry"]["narrowest_throat_spacings"] is None
          and not any(w in text.lower() for w in ("nan", "infinity", ": inf")),
          "undefined values are null in result.json")


{"options": options, "directory": directory, "disk": disk, "signals": signals, "json": json_files}[TEST]()
sys.exit(1 if failures else 0)
