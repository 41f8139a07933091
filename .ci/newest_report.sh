#!/usr/bin/env bash
# The newest releases (issue 23): install `.[dev]` without the lock into a fresh venv, so
# that every tool and every dependency comes at its newest release, and run the checks of
# `make test` with it. A failure here is news about a new release, not a broken main: it
# is printed as a report and never fails CI (this script always exits 0). Each line of the
# runs' output is prefixed with "[newest]" so that it cannot be taken for the main suite's.
# Called by .ci/run after the main suite and the package checks.
set -uo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/pipeweld-newest.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
say() { printf '[newest] %s\n' "$*"; }
tag() { sed -u 's/^/[newest] /'; }

say "a fresh venv with the newest releases of everything, tools included (no lock)"
"$PYTHON" -m venv "$WORK/venv"
V=$WORK/venv/bin
if ! { "$V/python" -m pip install --quiet --upgrade pip \
       && "$V/python" -m pip install --quiet --upgrade --upgrade-strategy eager -e '.[dev]'; } \
     > "$WORK/install.log" 2>&1; then
  tag < "$WORK/install.log" | tail -20
  say "REPORT: the newest releases do not install together (above); CI goes on"
  exit 0
fi

# The versions that differ from the lock and from the main suite's environment.
"$V/python" - constraints/dev.txt <<'PY' | tag
import re
import sys
from importlib.metadata import distributions

lock = {}
for line in open(sys.argv[1]):
    if "==" in line and not line.startswith("#"):
        name, version = line.strip().split("==")
        lock[name] = version
canon = lambda n: re.sub(r"[-_.]+", "-", n).lower()
installed = {canon(d.metadata["Name"]): d.version for d in distributions()}
newer = [f"{n} {lock[n]} -> {v}" for n, v in sorted(installed.items()) if n in lock and lock[n] != v]
print("tools newer than the lock:", ", ".join(newer) if newer else "none")
PY

failed=()
check() {
  local name=$1; shift
  say "\$ $name"
  if ! "$@" 2>&1 | tag; then failed+=("$name"); fi
}
check "ruff check ." "$V/ruff" check .
check "lint-imports" "$V/lint-imports"
check "mypy" "$V/mypy"
check "pytest -n 2" "$V/python" -m pytest -n 2 --dist worksteal -q -p no:cacheprovider

if [ ${#failed[@]} -eq 0 ]; then
  say "REPORT: everything passes with the newest releases"
else
  say "REPORT: with the newest releases these fail (news, not a CI failure): ${failed[*]}"
  say "REPORT: fix the code for them, or keep the lock, then refresh it (make lock) once they pass"
fi
exit 0
