#!/usr/bin/env python3
"""Runs every shipped scenario file (and the first trials of every study) with two builds of
mmsim and compares their metrics.csv and timeseries.csv byte for byte.

    tools/compare_outputs.py REV                 # this tree's build/mmsim against git revision REV
    tools/compare_outputs.py REV --new out/mmsim --trials 20 --jobs 2
    tools/compare_outputs.py --base-bin /path/to/old/mmsim --base-tree /path/to/old/checkout

REV is built once (Release, the mmsim target only) in a git worktree under
.cache/compare/<sha>/, which later calls reuse. Each side runs the scenario files of its own
tree, matched by their path under scenarios/, so a file whose keys were renamed is compared
with its old spelling. A file that differs is reported with its first differing line; where
the two headers differ, the columns present in both are compared as well, and the added and
removed columns are listed, so a change that only adds a column is told apart from one that
moves a number. Exit status: 0 when every compared file is identical, 1 otherwise, 2 on bad
use.
"""
import argparse
import concurrent.futures
import csv
import io
import os
import shutil
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
COMPARED = ("metrics.csv", "timeseries.csv")
# Files that are plans or folders of studies, not runs of their own.
PLAN_FILES = ("reproduce.yaml",)


def fail(message):
    print(f"compare_outputs: {message}", file=sys.stderr)
    sys.exit(2)


def git(*args, cwd=REPO):
    return subprocess.run(["git", *args], cwd=cwd, check=True, capture_output=True,
                          text=True).stdout.strip()


def build_revision(rev, jobs):
    """The mmsim binary and the checkout of REV, built once under .cache/compare/."""
    try:
        sha = git("rev-parse", "--verify", f"{rev}^{{commit}}")
    except subprocess.CalledProcessError:
        fail(f"'{rev}' is not a git revision of {REPO}")
    tree = os.path.join(REPO, ".cache", "compare", sha)
    binary = os.path.join(tree, "build", "mmsim")
    if not os.path.exists(binary):
        if not os.path.isdir(tree):
            os.makedirs(os.path.dirname(tree), exist_ok=True)
            git("worktree", "add", "--detach", tree, sha)
        print(f"compare_outputs: building {rev} ({sha[:10]}) in {tree}", flush=True)
        launcher = ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"] if shutil.which("ccache") else []
        subprocess.run(["cmake", "-S", tree, "-B", os.path.join(tree, "build"),
                        "-DCMAKE_BUILD_TYPE=Release", *launcher], check=True,
                       stdout=subprocess.DEVNULL)
        subprocess.run(["cmake", "--build", os.path.join(tree, "build"), "-j", str(jobs),
                        "--target", "mmsim"], check=True, stdout=subprocess.DEVNULL)
    return binary, tree


def scenario_files(tree):
    """Relative paths of the run files and of the study files under TREE/scenarios."""
    runs, studies = [], []
    root = os.path.join(tree, "scenarios")
    for folder, _, names in os.walk(root):
        for name in sorted(names):
            if not name.endswith(".yaml") or name in PLAN_FILES:
                continue
            rel = os.path.relpath(os.path.join(folder, name), root)
            (studies if rel.split(os.sep)[0] == "studies" else runs).append(rel)
    return sorted(runs), sorted(studies)


def run_one(binary, tree, rel, out, trials):
    """Runs one file into OUT; returns '' or the tail of mmsim's error output."""
    path = os.path.join(tree, "scenarios", rel)
    if rel.split(os.sep)[0] == "studies":
        cmd = [binary, "study", "run", path, "--trials", str(trials), "--jobs", "1",
               "--no-progress", "--out", out]
    else:
        cmd = [binary, "run", path, "--out", out]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        return f"exit {done.returncode}: {(done.stderr or done.stdout).strip()[-400:]}"
    return ""


def read_table(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def compare_common_columns(a_rows, b_rows):
    """'' when the columns present in both agree cell for cell, or where they first differ."""
    a_head, b_head = a_rows[0], b_rows[0]
    common = [c for c in a_head if c in b_head]
    if len(a_rows) != len(b_rows):
        return f"{len(a_rows) - 1} rows against {len(b_rows) - 1}"
    ai = [a_head.index(c) for c in common]
    bi = [b_head.index(c) for c in common]
    for line, (ra, rb) in enumerate(zip(a_rows[1:], b_rows[1:]), start=2):
        for c, i, j in zip(common, ai, bi):
            if ra[i] != rb[j]:
                return f"line {line}, column '{c}': {ra[i]} against {rb[j]}"
    return ""


def compare_file(a, b):
    """(verdict, detail): identical, differs, added-columns-only, missing."""
    if not os.path.exists(a) or not os.path.exists(b):
        return "missing", ("only in the new run" if os.path.exists(b) else
                           "only in the base run" if os.path.exists(a) else "in neither run")
    with open(a, "rb") as fa, open(b, "rb") as fb:
        da, db = fa.read(), fb.read()
    if da == db:
        return "identical", ""
    a_rows, b_rows = read_table(a), read_table(b)
    if a_rows and b_rows and a_rows[0] != b_rows[0]:
        added = [c for c in b_rows[0] if c not in a_rows[0]]
        removed = [c for c in a_rows[0] if c not in b_rows[0]]
        where = compare_common_columns(a_rows, b_rows)
        columns = f"added {added or '[]'}, removed {removed or '[]'}"
        if not where:
            return "columns", columns + "; every common column identical"
        return "differs", columns + "; " + where
    for line, (la, lb) in enumerate(zip(da.splitlines(), db.splitlines()), start=1):
        if la != lb:
            return "differs", f"line {line}: {la[:120].decode()} | {lb[:120].decode()}"
    return "differs", "one file is a prefix of the other"


def run_files(rel):
    """Relative paths, inside a run's output folder, of the files compared for REL."""
    name = os.path.splitext(os.path.basename(rel))[0]
    return [os.path.join(name, f) for f in COMPARED]


def study_files(out_dir):
    found = []
    for folder, _, names in os.walk(out_dir):
        for f in names:
            if f in COMPARED:
                found.append(os.path.relpath(os.path.join(folder, f), out_dir))
    return sorted(found)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("rev", nargs="?", help="git revision to compare against")
    parser.add_argument("--base-bin", help="an mmsim binary instead of building REV")
    parser.add_argument("--base-tree", help="the checkout whose scenarios/ --base-bin runs")
    parser.add_argument("--new", default=os.path.join(REPO, "build", "mmsim"),
                        help="the mmsim binary of this tree (default: build/mmsim)")
    parser.add_argument("--trials", type=int, default=20, help="trials of each study (20)")
    parser.add_argument("--jobs", type=int, default=2, help="runs at once (2)")
    parser.add_argument("--only", action="append", default=[],
                        help="compare only files whose path under scenarios/ starts so")
    parser.add_argument("--keep", help="keep both runs' outputs in this folder")
    args = parser.parse_args()

    if args.base_bin:
        base_bin, base_tree = os.path.abspath(args.base_bin), os.path.abspath(
            args.base_tree or REPO)
    elif args.rev:
        base_bin, base_tree = build_revision(args.rev, args.jobs)
    else:
        fail("give a git revision or --base-bin")
    new_bin = os.path.abspath(args.new)
    for b in (base_bin, new_bin):
        if not os.access(b, os.X_OK):
            fail(f"no mmsim binary at {b}")

    runs, studies = scenario_files(REPO)
    base_runs, base_studies = scenario_files(base_tree)
    files = [r for r in runs + studies
             if not args.only or any(r.startswith(p) for p in args.only)]
    only_new = [r for r in files if r not in base_runs + base_studies]
    files = [r for r in files if r not in only_new]

    work = args.keep or tempfile.mkdtemp(prefix="mmsim_compare_")
    os.makedirs(work, exist_ok=True)
    jobs = []
    for rel in files:
        for side, binary, tree in (("base", base_bin, base_tree), ("new", new_bin, REPO)):
            out = os.path.join(work, side, os.path.dirname(rel))
            jobs.append((rel, side, binary, tree, out))
    errors = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {pool.submit(run_one, b, t, rel, out, args.trials): (rel, side)
                   for rel, side, b, t, out in jobs}
        for f in concurrent.futures.as_completed(futures):
            err = f.result()
            if err:
                errors[futures[f]] = err

    counts = {"identical": 0, "columns": 0, "differs": 0, "missing": 0}
    for rel in files:
        if (rel, "base") in errors or (rel, "new") in errors:
            for side in ("base", "new"):
                if (rel, side) in errors:
                    print(f"FAILED    {rel} ({side}): {errors[(rel, side)]}")
            counts["missing"] += 1
            continue
        folder = os.path.dirname(rel)
        if rel in studies:
            name = os.path.splitext(os.path.basename(rel))[0]
            targets = sorted(set(study_files(os.path.join(work, "base", folder, name))) |
                             set(study_files(os.path.join(work, "new", folder, name))))
            targets = [os.path.join(name, t) for t in targets]
        else:
            targets = run_files(rel)
        verdicts = []
        for t in targets:
            v, detail = compare_file(os.path.join(work, "base", folder, t),
                                     os.path.join(work, "new", folder, t))
            counts[v] += 1
            if v != "identical":
                verdicts.append(f"    {v:9s} {os.path.join(folder, t)}: {detail}")
        state = "identical" if not verdicts else "DIFFERS"
        print(f"{state:9s} {rel} ({len(targets)} files)")
        for line in verdicts:
            print(line)
    for rel in only_new:
        print(f"new       {rel} (not in the base tree; not compared)")
    print(f"\n{counts['identical']} identical, {counts['columns']} with added or removed "
          f"columns only, {counts['differs']} differing, {counts['missing']} missing or failed")
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    else:
        print(f"outputs kept in {work}")
    return 0 if counts["differs"] == counts["missing"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
