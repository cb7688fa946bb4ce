#!/usr/bin/env python3
"""Run a command; pass only if it exits with the expected status and its output matches.

  tests/expect_output.py [--status N] REGEX COMMAND [ARG...]

The command's stdout and stderr are passed through. This script exits 0 if the command exited
with status N (default 0) and REGEX (Python syntax) matches somewhere in its stdout or its
stderr; otherwise it says why on stderr and exits 1. A command killed by a signal always fails.
For ctest entries: PASS_REGULAR_EXPRESSION alone ignores the exit status, so a program that
prints the expected line and then fails or crashes would pass.
"""
import re
import signal
import subprocess
import sys


def main(argv):
    status = 0
    if len(argv) >= 2 and argv[0] == "--status":
        status = int(argv[1])
        argv = argv[2:]
    if len(argv) < 2:
        print("usage: expect_output.py [--status N] REGEX COMMAND [ARG...]", file=sys.stderr)
        return 2
    pattern, cmd = re.compile(argv[0]), argv[1:]
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    except OSError as e:
        print(f"expect_output.py: {cmd[0]}: cannot run: {e}", file=sys.stderr)
        return 1
    out, err = p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace")
    sys.stdout.write(out)
    sys.stderr.write(err)
    sys.stdout.flush()
    problems = []
    if p.returncode < 0:
        try:
            name = signal.Signals(-p.returncode).name
        except ValueError:
            name = f"signal {-p.returncode}"
        problems.append(f"killed by {name}")
    elif p.returncode != status:
        problems.append(f"exit status {p.returncode}, expected {status}")
    if not (pattern.search(out) or pattern.search(err)):
        problems.append(f"no output matches {argv[0]!r}")
    if problems:
        print(f"expect_output.py: FAIL: {' '.join(cmd)}: {'; '.join(problems)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
