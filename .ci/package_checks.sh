#!/usr/bin/env bash
# Package checks (issue 11): test pipeweld the way users install it, not only editable.
#   1. build the sdist and the wheel, and check what the wheel holds (scripts/check_wheel.py);
#   2. install that wheel, not editable, into a fresh venv and run `pipeweld weld` from a
#      folder outside the checkout;
#   3. run the test suite once against the lowest declared dependency versions
#      (constraints/lowest.txt) in another fresh venv.
# Called by .ci/run after `make test`, and by `make package-check`. Everything goes to a
# temporary folder, removed at the end (KEEP_WORK=1 keeps it). About 5 minutes with a
# warm pip cache.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
PYTHON=${PYTHON:-python3}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/pipeweld-package-check.XXXXXX")
if [ "${KEEP_WORK:-0}" = 1 ]; then
  trap 'echo "[package-check] kept $WORK"' EXIT
else
  trap 'rm -rf "$WORK"' EXIT
fi

step() { printf '\n[package-check %4ds] %s\n' "$SECONDS" "$*"; }
fail() { echo "[package-check] FAILED: $*" >&2; exit 1; }
# pip, without this machine's notes about the local wheel folders that it skips.
pip_quiet() { "$@" 2>&1 | { grep -v "^WARNING: Location 'file:///opt/" || true; }; }

"$PYTHON" -c 'import sys; print("[package-check] Python", sys.version.split()[0])'

# ------------------------------------------------------------------ 1. build and check
step "build the sdist and the wheel into $WORK/dist"
BUILDER=$ROOT/.venv/bin/python
if ! "$BUILDER" -c "import build" 2>/dev/null; then
  "$PYTHON" -m venv "$WORK/venv-build"
  BUILDER=$WORK/venv-build/bin/python
  pip_quiet "$BUILDER" -m pip install --quiet build
fi
pip_quiet "$BUILDER" -m build --outdir "$WORK/dist" "$ROOT" > "$WORK/build.log" \
  || { tail -40 "$WORK/build.log"; fail "python -m build"; }
if grep -E "BuildBackendWarning|SetuptoolsDeprecationWarning|is absent from the .packages." \
     "$WORK/build.log"; then
  fail "the build warns (above; the whole log is $WORK/build.log with KEEP_WORK=1)"
fi
ls -l "$WORK/dist"
"$PYTHON" scripts/check_wheel.py "$WORK/dist"
WHEEL=$(ls "$WORK"/dist/pipeweld-*.whl)

# ------------------------------------------------ 2. the wheel, outside the checkout
step "install the wheel into a fresh venv (not editable)"
"$PYTHON" -m venv "$WORK/venv-wheel"
VW=$WORK/venv-wheel/bin
pip_quiet "$VW/python" -m pip install --quiet "$WHEEL"
if "$VW/python" -m pip show --quiet example-robot-data >/dev/null 2>&1; then
  fail "the wheel's runtime dependencies pull in example-robot-data (a test extra)"
fi

mkdir "$WORK/elsewhere"
cd "$WORK/elsewhere"
step "pipeweld weld --no-verify -o OUT, from $PWD"
"$VW/python" - "$WORK/venv-wheel" <<'EOF'
import sys
from pathlib import Path

import pipeweld
from pipeweld.resources import description_dir

venv = Path(sys.argv[1]).resolve()
for what, path in (("pipeweld", Path(pipeweld.__file__)), ("robot description", description_dir())):
    if venv not in path.resolve().parents:
        sys.exit(f"[package-check] {what} comes from {path}, not from the venv {venv}")
    print(f"[package-check] {what}: {path}")
EOF
"$VW/pipeweld" weld --no-verify -o OUT --quiet
for f in trajectory.csv summary.json report.md robot.urdf workcell.urdf; do
  test -s "OUT/$f" || fail "pipeweld weld wrote no OUT/$f"
done
"$VW/python" -c "import json; json.load(open('OUT/summary.json'))"
"$VW/python" -c "import pipeweld.config.loading as c; c.load_config()"
test "$("$VW/python" -m pipeweld --version)" = "$("$VW/pipeweld" --version)" \
  || fail "python -m pipeweld --version differs from pipeweld --version"
echo "[package-check] OUT: $(ls OUT | tr '\n' ' ')"
cd "$ROOT"

# --------------------------------------------------- 3. the lowest dependency versions
step "install the lowest declared versions (constraints/lowest.txt) and the test extra"
"$PYTHON" -m venv "$WORK/venv-lowest"
VL=$WORK/venv-lowest/bin
pip_quiet "$VL/python" -m pip install --quiet --upgrade pip
pip_quiet "$VL/python" -m pip install --quiet -c constraints/lowest.txt -c constraints/dev.txt -e ".[test]"
"$VL/python" - constraints/lowest.txt <<'EOF'
import sys
from importlib.metadata import version

pins = [line.split("==") for line in open(sys.argv[1]).read().splitlines()
        if line.strip() and not line.startswith("#")]
wrong = [f"{n}=={v} (installed {version(n)})" for n, v in pins if version(n) != v]
if wrong:
    sys.exit(f"[package-check] not the lowest versions: {', '.join(wrong)}")
print("[package-check] lowest:", " ".join(f"{n}=={v}" for n, v in pins))
EOF
step "the test suite against the lowest versions"
"$VL/python" -m pytest -n 2 --dist worksteal -q -p no:cacheprovider

step "the lowest versions' weld trajectory against the wheel's (informational)"
(cd "$WORK/elsewhere" && "$VL/pipeweld" weld --no-verify -o OUT-lowest --quiet)
if cmp -s "$WORK/elsewhere/OUT/trajectory.csv" "$WORK/elsewhere/OUT-lowest/trajectory.csv"; then
  echo "[package-check] trajectory.csv: byte-identical with the lowest and the newest versions"
else
  echo "[package-check] note: trajectory.csv differs between the lowest and the newest versions"
fi
step "package checks passed"
