#!/usr/bin/env python3
"""Runs every case of cases.txt through the bucketdem binary and checks that bad input is
refused cleanly: no signal, no hang (a per-case timeout), the case's expected exit code,
which must be one that README's exit-code table documents for that command, and a first
stderr line "bucketdem ..." (stdout's, when stderr is empty) that holds the case's substring (the file and the key or row)
and is at most MAX_FIRST_LINE characters long.

cases.txt: one case a line, "CODE<TAB>SUBSTRING<TAB>ARGUMENTS"; '#' starts a comment line.
ARGUMENTS are split as a shell would (shlex) after these are replaced: {in} a copy of this
folder's inputs/ in which "{scenes}" inside the files (scenes extended, run folders' scene
paths) is the repository's scenes/ folder, {gen} the large inputs that generated_inputs() writes (too big to keep in git),
{scenes}, {assets} and {tests} the repository's folders, {out} a fresh folder of the case's own. Cases run with one OpenMP thread, four at a time.

Usage: run_cases.py BUCKETDEM WORK_DIR"""
import concurrent.futures
import os
import pathlib
import shlex
import shutil
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
TIMEOUT_S = 30
MAX_FIRST_LINE = 1000  # characters: a huge cell or key is quoted short, never echoed whole
# README's exit-code table: the codes each command may return besides 0, 1, 2 and 3
EXTRA_CODES = {
    "run": {4, 5}, "calibrate-repose": {4}, "bench": {4, 5}, "compare": {4, 5}, "synthesize": {4, 5},
    "diagnose": {4, 5}, "calibrate": {4, 5}, "render": {5}, "imgdiff": {5}, "step-check": {4},
}


def generated_inputs(folder):
    """Writes the inputs whose size is the point: a cell of 10 MB, 20 000 unknown keys."""
    small_dig = ROOT / "scenes" / "small-dig.yaml"
    rig = (ROOT / "scenes" / "measured" / "small-dig-rig.csv").read_text()
    rig_meta = (ROOT / "scenes" / "measured" / "small-dig-rig.meta.yaml").read_text()
    header, first, rest = rig.split("\n", 2)
    trajectory = "time_s,x_m,z_m,pitch_deg\n0,"
    files = {
        "many-unknown.yaml": f"extends: {small_dig}\n" + "".join(f"unknown_{i}: {i}\n" for i in range(20000)),
        "long-flow-list.yaml": f"extends: {small_dig}\nrender:\n  snapshot_times_s: [" + ",".join(["1"] * 300000) + "]\n",
        "huge-number-cell.csv": trajectory + "9" * 10_000_000 + ",0.05,0\n",
        "huge-text-cell.csv": trajectory + "x" * 10_000_000 + ",0.05,0\n",
        "huge-measured-cell.csv": header + "\n0," + "1" * 10_000_000 + "," + first.split(",", 2)[2] + "\n" + rest,
        "huge-measured-cell.meta.yaml": rig_meta,
        "many-bad-cells.csv": header + "\n" + "x,x,x,x,x,x,x\n" * 200000,
        "many-bad-cells.meta.yaml": rig_meta,
    }
    folder.mkdir(parents=True)
    for name, text in files.items():
        (folder / name).write_text(text)


def documented(command, code):
    return code in {0, 1, 2, 3} or code in EXTRA_CODES.get(command, set())


def read_cases():
    cases = []
    for number, line in enumerate((HERE / "cases.txt").read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        code, substring, arguments = line.split("\t")
        cases.append((number, int(code), substring, arguments))
    return cases


def placed_inputs(folder):
    """inputs/ copied to folder, "{scenes}" in every file replaced by the repository's scenes/
    (the inputs name the scenes they extend without knowing where the checkout lies)"""
    shutil.copytree(HERE / "inputs", folder)
    scenes = str(ROOT / "scenes").encode()
    for path in folder.rglob("*"):
        if path.is_file() and b"{scenes}" in (data := path.read_bytes()):
            path.write_bytes(data.replace(b"{scenes}", scenes))


def run_case(binary, work, case):
    number, code, substring, arguments = case
    out = work / f"case-{number}"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    text = (arguments.replace("{in}", str(work / "inputs")).replace("{gen}", str(work / "generated"))
            .replace("{scenes}", str(ROOT / "scenes")).replace("{tests}", str(ROOT / "tests"))
            .replace("{assets}", str(ROOT / "assets")).replace("{out}", str(out)))
    argv = [binary] + shlex.split(text)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="PASSIVE")
    where = f"cases.txt:{number}: {arguments}"
    try:
        done = subprocess.run(argv, cwd=out, env=env, capture_output=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return f"{where}: HANG (no exit in {TIMEOUT_S} s)"
    stderr = done.stderr.decode(errors="replace")
    # a finding that is no error (imgdiff's "DIFFERENT", exit 1) is reported on stdout
    first = (stderr or done.stdout.decode(errors="replace")).split("\n", 1)[0]
    command = argv[1] if len(argv) > 1 else ""
    if done.returncode < 0:
        return f"{where}: CRASH (signal {-done.returncode}): {first}"
    if not documented(command, done.returncode):
        return f"{where}: exit {done.returncode} is not documented for '{command}': {first}"
    if done.returncode != code:
        return f"{where}: exit {done.returncode}, expected {code}: {first}"
    if code != 0 and ((stderr and not first.startswith("bucketdem")) or substring not in first):
        return f"{where}: first stderr line lacks '{substring}': {first[:MAX_FIRST_LINE]}"
    if len(first) > MAX_FIRST_LINE:
        return f"{where}: first stderr line of {len(first)} characters: {first[:200]}..."
    shutil.rmtree(out, ignore_errors=True)
    return None


def main():
    binary, work = str(pathlib.Path(sys.argv[1]).resolve()), pathlib.Path(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    generated_inputs(work / "generated")
    placed_inputs(work / "inputs")
    cases = read_cases()
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        failures = [f for f in pool.map(lambda c: run_case(binary, work, c), cases) if f]
    for f in failures:
        print(f)
    print(f"bad inputs: {len(cases)} cases, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
