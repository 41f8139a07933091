"""Mutation score of pipeweld's core maths: a small AST mutation runner (``make mutation``).

Each mutant changes one node of one core module -- ``+`` <-> ``-``, ``*`` <-> ``/``,
``<`` <-> ``<=``, ``>`` <-> ``>=``, ``==`` <-> ``!=``, ``min`` <-> ``max`` (builtins,
``np.minimum``/``np.maximum``, ``.min()``/``.max()``, ``argmin``/``argmax``), a float
constant times 1.01, a sign negated (``-x`` -> ``x``), ``and`` <-> ``or``, a returned
tuple's first two items swapped or a returned value negated -- and runs the fast tests
of that module (``tests/<layer>/test_<module>.py``, stop at the first failure, with a
timeout). A mutant is *killed* when the tests fail or time out, and *survives* when
they pass.

The mutated module is never written to the source tree: each test run gets it through
an import hook (a meta-path finder placed before the editable install's), so runs are
independent and an interrupted run leaves nothing behind.

Mutants are sampled with a fixed seed (``--per-module``, ``--seed``) so a run is
bounded and repeatable; ``--per-module 0`` runs them all. Prints killed/survived per
module, each survivor (line and mutation), and the score = killed / (killed + survived).

Usage: ``python scripts/mutation_score.py [--per-module N] [--jobs J] [--timeout S]``
"""

from __future__ import annotations

import argparse
import ast
import copy
import functools
import json
import os
import random
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: The core modules and their fast tests.
MODULES = {
    "pipeweld.geometry.ik": "tests/geometry/test_ik.py",
    "pipeweld.geometry.seam": "tests/geometry/test_seam.py",
    "pipeweld.motion.time_law": "tests/motion/test_time_law.py",
    "pipeweld.geometry.clearance": "tests/geometry/test_clearance.py",
    "pipeweld.geometry.kinematics": "tests/geometry/test_kinematics.py",
    "pipeweld.dynamics.newton_euler": "tests/dynamics/test_newton_euler.py",
}

BINOP_SWAP = {ast.Add: ast.Sub, ast.Sub: ast.Add, ast.Mult: ast.Div, ast.Div: ast.Mult}
CMP_SWAP = {
    ast.Lt: ast.LtE, ast.LtE: ast.Lt, ast.Gt: ast.GtE, ast.GtE: ast.Gt,
    ast.Eq: ast.NotEq, ast.NotEq: ast.Eq,
}
NAME_SWAP = {
    "min": "max", "max": "min", "minimum": "maximum", "maximum": "minimum",
    "argmin": "argmax", "argmax": "argmin", "amin": "amax", "amax": "amin",
}

#: Run inside each test process: serve the mutated source for one module, then pytest.
BOOTSTRAP = r"""
import importlib.abc, importlib.util, os, sys
name, path = os.environ["MUT_MODULE"], os.environ["MUT_PATH"]
src = open(os.environ["MUT_SRC"]).read()
class Loader(importlib.abc.Loader):
    def create_module(self, spec): return None
    def exec_module(self, module): exec(compile(src, path, "exec"), module.__dict__)
class Finder(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, target=None, *_):
        if fullname != name: return None
        return importlib.util.spec_from_file_location(fullname, path, loader=Loader())
sys.meta_path.insert(0, Finder())
import pytest
sys.exit(pytest.main(sys.argv[1:]))
"""


@dataclass(frozen=True)
class Mutant:
    """One mutation: the index of the node it changes in the module's walk order."""

    module: str
    index: int
    line: int
    what: str


def _docstring_ids(tree: ast.AST) -> set[int]:
    ids = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.FunctionDef, ast.ClassDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                ids.add(id(body[0].value))
    return ids


def _mutation(node: ast.AST, skip: set[int]) -> str | None:
    """What mutating ``node`` would do, or None when no operator applies."""
    if isinstance(node, ast.BinOp) and type(node.op) in BINOP_SWAP:
        return f"{type(node.op).__name__} -> {BINOP_SWAP[type(node.op)].__name__}"
    if isinstance(node, ast.Compare) and len(node.ops) == 1 and type(node.ops[0]) in CMP_SWAP:
        return f"{type(node.ops[0]).__name__} -> {CMP_SWAP[type(node.ops[0])].__name__}"
    if isinstance(node, ast.Name) and node.id in NAME_SWAP:
        return f"{node.id} -> {NAME_SWAP[node.id]}"
    if isinstance(node, ast.Attribute) and node.attr in NAME_SWAP:
        return f".{node.attr} -> .{NAME_SWAP[node.attr]}"
    if isinstance(node, ast.Constant) and id(node) not in skip:
        if isinstance(node.value, float) and node.value != 0.0:
            return f"constant {node.value!r} * 1.01"
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        return "negation removed"
    if isinstance(node, ast.BoolOp):
        return "and <-> or"
    if isinstance(node, ast.Return) and node.value is not None:
        if isinstance(node.value, ast.Tuple) and len(node.value.elts) >= 2:
            return "returned tuple items 0 and 1 swapped"
        if not isinstance(node.value, (ast.Call, ast.Constant)) or _is_numeric_call(node.value):
            return "returned value negated"
    return None


def _is_numeric_call(node: ast.AST) -> bool:
    return isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and (
        node.func.attr in {"sum", "min", "max", "hypot", "arctan2", "stack", "concatenate"}
    )


def _apply(node: ast.AST) -> None:
    """Mutate ``node`` in place (the operator :func:`_mutation` named)."""
    if isinstance(node, ast.BinOp):
        node.op = BINOP_SWAP[type(node.op)]()
    elif isinstance(node, ast.Compare):
        node.ops = [CMP_SWAP[type(node.ops[0])]()]
    elif isinstance(node, ast.Name):
        node.id = NAME_SWAP[node.id]
    elif isinstance(node, ast.Attribute):
        node.attr = NAME_SWAP[node.attr]
    elif isinstance(node, ast.Constant) and isinstance(node.value, float):
        node.value = node.value * 1.01
    elif isinstance(node, ast.UnaryOp):
        node.op = ast.UAdd()
    elif isinstance(node, ast.BoolOp):
        node.op = ast.Or() if isinstance(node.op, ast.And) else ast.And()
    elif isinstance(node, ast.Return):
        assert node.value is not None
        if isinstance(node.value, ast.Tuple):
            elts = node.value.elts
            elts[0], elts[1] = elts[1], elts[0]
        else:
            node.value = ast.UnaryOp(op=ast.USub(), operand=node.value)


def _source_path(module: str) -> Path:
    return ROOT / (module.replace(".", "/") + ".py")


@functools.cache
def _source(module: str) -> str:
    """The module's source as read once at the start (edits during a run do not count)."""
    return _source_path(module).read_text()


def enumerate_mutants(module: str) -> list[Mutant]:
    """Every mutation site of ``module``, in AST walk order."""
    tree = ast.parse(_source(module))
    skip = _docstring_ids(tree)
    out = []
    for index, node in enumerate(ast.walk(tree)):
        what = _mutation(node, skip)
        # Annotations are strings under `from __future__ import annotations`: never mutated.
        if what is not None:
            out.append(Mutant(module, index, getattr(node, "lineno", 0), what))
    return out


def mutant_source(mutant: Mutant) -> str:
    """The module's source with ``mutant`` applied."""
    tree = ast.parse(_source(mutant.module))
    node = list(ast.walk(tree))[mutant.index]
    _apply(node)
    return ast.unparse(ast.fix_missing_locations(copy.deepcopy(tree)))


def run_tests(module: str, source: str | None, timeout: float) -> str:
    """'passed', 'failed' or 'timeout' of the module's tests with ``source`` served for it."""
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as fh:
        fh.write(source if source is not None else _source(module))
    env = dict(os.environ, MUT_MODULE=module, MUT_PATH=str(_source_path(module)),
               MUT_SRC=fh.name, PYTHONDONTWRITEBYTECODE="1")
    cmd = [sys.executable, "-c", BOOTSTRAP, "-x", "-q", "-p", "no:cacheprovider",
           MODULES[module]]
    try:
        proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, timeout=timeout)
        return "passed" if proc.returncode == 0 else "failed"
    except subprocess.TimeoutExpired:
        return "timeout"
    finally:
        os.unlink(fh.name)


def main(argv: list[str] | None = None) -> int:
    """Run the sampled mutants and print the score; exit 1 if a baseline fails."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--per-module", type=int, default=40, help="mutants per module (0: all)")
    ap.add_argument("--seed", type=int, default=12)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60.0, help="per mutant run [s]")
    ap.add_argument("--json", type=Path, help="also write the results here")
    args = ap.parse_args(argv)
    start = time.monotonic()
    rng = random.Random(args.seed)
    chosen: list[Mutant] = []
    for module in MODULES:
        if run_tests(module, None, args.timeout) != "passed":
            print(f"baseline tests of {module} ({MODULES[module]}) fail: no score")
            return 1
        sites = enumerate_mutants(module)
        n = len(sites) if args.per_module <= 0 else min(args.per_module, len(sites))
        picked = sorted(rng.sample(sites, n), key=lambda m: m.index)
        print(f"{module}: {len(sites)} mutation sites, running {n}", flush=True)
        chosen.extend(picked)

    done = iter(range(1, len(chosen) + 1))

    def one(m: Mutant) -> tuple[Mutant, str]:
        try:
            src = mutant_source(m)
            compile(src, m.module, "exec")
        except Exception:  # an operator that yields no valid module is not a mutant
            return m, "invalid"
        result = run_tests(m.module, src, args.timeout)
        count = next(done)
        if count % 20 == 0:
            print(f"  {count}/{len(chosen)} mutants run", flush=True)
        return m, result

    with ThreadPoolExecutor(args.jobs) as pool:
        results = list(pool.map(one, chosen))
    print()
    print(f"{'module':34s} {'mutants':>7s} {'killed':>7s} {'survived':>8s} {'score':>7s}")
    total_k = total_s = 0
    for module in MODULES:
        rows = [r for m, r in results if m.module == module and r != "invalid"]
        k = sum(r != "passed" for r in rows)
        s = len(rows) - k
        total_k, total_s = total_k + k, total_s + s
        score = f"{100.0 * k / len(rows):.1f}%" if rows else "-"
        print(f"{module:34s} {len(rows):7d} {k:7d} {s:8d} {score:>7s}")
    n_all = total_k + total_s
    print(f"{'total':34s} {n_all:7d} {total_k:7d} {total_s:8d} "
          f"{100.0 * total_k / max(n_all, 1):6.1f}%")
    print("\nsurvivors:")
    for m, r in results:
        if r == "passed":
            print(f"  {m.module}:{m.line}  {m.what}")
    print(f"\nmutation score {total_k}/{n_all} = {100.0 * total_k / max(n_all, 1):.1f}% "
          f"(seed {args.seed}, {args.per_module or 'all'} per module, "
          f"{time.monotonic() - start:.0f} s)")
    if args.json:
        args.json.write_text(json.dumps([{**m.__dict__, "result": r} for m, r in results],
                                        indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
