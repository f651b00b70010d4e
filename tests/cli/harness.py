"""Shared by the CLI end-to-end tests (cli_test.py, plan_test.py): the binary and source
directory from argv, a non-fatal check that collects failures, a runner for one verb, and the
exit that reports them."""
import pathlib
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


def finish(name):
    print(f"{name}:", "FAILED" if failures else "ok", f"({len(failures)} failures)")
    sys.exit(1 if failures else 0)
