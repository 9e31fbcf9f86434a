#!/usr/bin/env python3
"""Faults a hostile but realistic user meets: bad command lines, a second run
into one output directory, --overwrite, a full disk, SIGINT/SIGTERM, JSON
that must parse, checkpoint and restart. Each check prints what it measured;
exit 1 on a failure.

usage: faults.py PORESPH WORKDIR TEST
TEST is one of: options, directory, disk, signals, json, restart.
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
import numpy as np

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
    check(p.returncode == 0 and r["scene"]["scene"]["name"] == 'a "quoted" name\\' and r["scene_file"] == scene,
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


TIMING = {"wall_time_s", "loop_time_s", "particle_steps_per_s", "build_time_s", "state_readbacks"}


def same_numbers(a, b, tol):
    """a and b (parsed JSON or CSV cells) equal, numbers to a relative tol."""
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(k in TIMING or same_numbers(a[k], b[k], tol) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(same_numbers(x, y, tol) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float):
        return a == b or abs(a - b) <= tol * max(abs(a), abs(b))
    return a == b


def csv_cells(path):
    cells = []
    for line in open(path).read().splitlines()[1:]:
        for c in line.split(","):
            try:
                cells.append(float(c))
            except ValueError:
                cells.append(c)
    return cells


def same_run(a, b, what):
    """The output of a run continued from a checkpoint equals the continuous
    run's: bit for bit on Serial, to 1e-12 elsewhere (the issue's bar)."""
    ra = json.load(open(os.path.join(a, "result.json")))
    rb = json.load(open(os.path.join(b, "result.json")))
    tol = 0.0 if "Serial" in ra["backend"] else 1e-12
    ts = same_numbers(csv_cells(os.path.join(a, "timeseries.csv")), csv_cells(os.path.join(b, "timeseries.csv")), tol)
    res = same_numbers(ra, rb, tol)
    snaps = sorted(os.path.basename(f) for f in glob.glob(os.path.join(a, "snapshot_*.h5")))
    snap_ok = snaps == sorted(os.path.basename(f) for f in glob.glob(os.path.join(b, "snapshot_*.h5")))
    for name in snaps if snap_ok else []:
        with h5py.File(os.path.join(a, name)) as fa, h5py.File(os.path.join(b, name)) as fb:
            sets = []
            fa.visititems(lambda k, item: sets.append(k) if isinstance(item, h5py.Dataset) else None)
            for k in sets:
                x, y = fa[k][...], fb[k][...]
                same = np.isnan(x) == np.isnan(y) if x.dtype.kind == "f" else np.ones(x.shape, bool)
                x, y = np.nan_to_num(x), np.nan_to_num(y)
                snap_ok = snap_ok and x.shape == y.shape and same.all() and (abs(x - y) <= tol * abs(x).max()).all()
    rows = len(open(os.path.join(a, "timeseries.csv")).read().splitlines()) - 1
    check(ts and res and snap_ok and rb["status"] == ra["status"],
          f"{what}: restarted = continuous ({'bit for bit' if tol == 0 else 'to 1e-12'}): time series ({rows} rows) "
          f"{ts}, result.json {res}, {len(snaps)} snapshots {snap_ok}; k = {ra.get('permeability', {}).get('k_m2')}"
          f" / {rb.get('permeability', {}).get('k_m2')}")


def interrupted_and_restarted(case, sets, name, stop=signal.SIGINT, after="checkpoint_000002.h5"):
    """Runs `case` once through, then again stopped by `stop` once `after`
    exists, restarts that one and compares."""
    args = []
    for kv in sets:
        args += ["--set", kv]
    whole, cut = os.path.join(WORK, name + "_whole"), os.path.join(WORK, name + "_cut")
    p = run(["run", case, "-o", whole, "-q"] + args)
    check(p.returncode == 0, f"{name}: continuous run, exit {p.returncode}")
    q = subprocess.Popen([EXE, "run", case, "-o", cut, "-q"] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    wait_for(os.path.join(cut, after))
    q.send_signal(stop)
    _, err = q.communicate(timeout=120)
    if stop == signal.SIGINT:
        r = json.load(open(os.path.join(cut, "result.json")))
        check(q.returncode == 130 and r["status"] == "interrupted" and "--restart " + cut in err and one_line(err),
              f"{name}: SIGINT: exit {q.returncode}, {err.strip()!r}")
    else:
        check(q.returncode == -stop, f"{name}: killed by {stop.name} (exit {q.returncode})")
    p = run(["run", case, "--restart", cut, "-q"] + args)
    check(p.returncode == 0, f"{name}: restart, exit {p.returncode} {p.stderr.strip()!r}")
    same_run(whole, cut, name)
    return whole, cut


def restart():
    cases = os.path.join(HERE, "..", "..", "cases")
    march = ["run.end_time=0.15", "run.checkpoint_interval=0.01", "output.snapshot_interval=0.02",
             "numerics.particles=fixed"]
    _, cut = interrupted_and_restarted(SMOKE, march, "march")
    kept = sorted(os.path.basename(f) for f in glob.glob(os.path.join(cut, "checkpoint_*.h5")))
    check(len(kept) == 2, f"the last two checkpoints are kept: {kept}")
    interrupted_and_restarted(SMOKE, march[:-1], "moving")
    interrupted_and_restarted(SMOKE, march, "killed", stop=signal.SIGKILL)
    interrupted_and_restarted(os.path.join(cases, "cylinder-2d-0.064.toml"), ["run.checkpoint_wall_interval=0.05"],
                              "steady", after="checkpoint_000003.h5")

    # An unreadable newest checkpoint: the one before it continues the run.
    newest = sorted(glob.glob(os.path.join(cut, "checkpoint_*.h5")))[-1]
    whole = cut.replace("_cut", "_whole")
    shutil.copytree(cut, cut + "2")
    open(newest.replace(cut, cut + "2"), "w").write("truncated")
    args = sum((["--set", kv] for kv in march), [])
    p = run(["run", SMOKE, "--restart", cut + "2", "-q"] + args)
    check(p.returncode == 0 and "unreadable" in p.stderr, f"a truncated newest checkpoint: the one before it is used "
                                                          f"(exit {p.returncode}, {p.stderr.strip()!r})")
    same_run(whole, cut + "2", "from the older checkpoint")

    # Refusals: one line, exit 2, the key named.
    p = run(["run", SMOKE, "--restart", cut, "-q", "--set", "fluid.viscosity=2"] + args)
    check(p.returncode == 2 and "'fluid.viscosity'" in p.stderr and one_line(p.stderr),
          f"a changed key: exit {p.returncode}, {p.stderr.strip()!r}")
    p = run(["run", SMOKE, "--restart", cut, "-q"] + args[:-2])
    check(p.returncode == 2 and "'numerics.particles'" in p.stderr and one_line(p.stderr),
          f"a key left out: exit {p.returncode}, {p.stderr.strip()!r}")
    empty = os.path.join(WORK, "empty")
    os.makedirs(empty)
    p = run(["run", SMOKE, "--restart", empty, "-q"])
    check(p.returncode == 2 and "no readable checkpoint" in p.stderr and one_line(p.stderr),
          f"no checkpoint: exit {p.returncode}, {p.stderr.strip()!r}")
    p = run(["run", SMOKE, "--restart", cut, "--overwrite"] + args)
    check(p.returncode == 2 and one_line(p.stderr), f"--restart with --overwrite: exit {p.returncode}, "
                                                    f"{p.stderr.strip()!r}")
    p = run(["run", SMOKE, "--restart", cut, "-q", "--set", "resolution.spacing=0.00025"] + args)
    check(p.returncode == 2 and "'resolution.spacing'" in p.stderr, f"another resolution: exit {p.returncode}")
    p = run(["check", SMOKE, "--set", "run.solver=steady", "--set", "numerics.particles=fixed", "--set",
             "run.checkpoint_interval=1"])
    check(p.returncode == 2 and "checkpoint_wall_interval" in p.stderr,
          f"steady solver with a simulated-time interval: exit {p.returncode}, {p.stderr.strip()!r}")


{"options": options, "directory": directory, "disk": disk, "signals": signals, "json": json_files,
 "restart": restart}[TEST]()
sys.exit(1 if failures else 0)
