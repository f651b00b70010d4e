"""Shared by the CLI end-to-end tests (cli_test.py, plan_test.py): the binary and source
directory from argv, a non-fatal check that collects failures, a runner for one verb, and the
exit that reports them."""
import json
import pathlib
import shutil
import subprocess
import sys

exe, root = sys.argv[1], pathlib.Path(sys.argv[2])
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run_verb(verb, spec, out, *extra):
    """`taskgrasp VERB SPEC -o OUT --force EXTRA...`, SPEC relative to the source directory."""
    return subprocess.run([exe, verb, str(root / spec), "-o", str(out), "--force", *extra],
                          capture_output=True, text=True)


def two_checkouts(tmp, spec, verb, *extra):
    """Copies the spec tree to two checkouts at different places and depths and runs
    `VERB SPEC -o out/r` in each from its own directory. Returns both run directories."""
    runs = []
    for name in ("alpha", "omega/deeper"):
        co = tmp / name / "checkout"
        for d in ("specs", "examples"):
            shutil.copytree(root / d, co / d)
        r = subprocess.run([exe, verb, spec, "-o", "out/r", *extra], cwd=co, capture_output=True, text=True)
        check(r.returncode == 0, f"{verb} {spec} in {co} exits 0 (got {r.returncode}: {r.stderr})")
        runs.append(co / "out/r")
    return runs


def same_run(a, b, what):
    """Every file of run directory a has b's bytes, but timings.json, which has the same keys."""
    names = sorted(p.name for p in a.iterdir())
    check(names == sorted(p.name for p in b.iterdir()), f"{what}: the same files ({names})")
    for n in names:
        if n == "timings.json":
            keys = lambda p: [sorted(s) for s in json.loads(p.read_text())["stages"]]
            check(keys(a / n) == keys(b / n), f"{what}: timings.json times the same stages")
        else:
            check((a / n).read_bytes() == (b / n).read_bytes(), f"{what}: {n} is the same on both checkouts")


def finish(name):
    print(f"{name}:", "FAILED" if failures else "ok", f"({len(failures)} failures)")
    sys.exit(1 if failures else 0)
