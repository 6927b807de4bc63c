#!/usr/bin/env python3
"""Checks that ParaView's Xdmf3 reader opens a snapshot series as intended.

Runs write_test_series into a temporary folder, reads snapshots.xdmf in pvpython
(paraview_read_series.py) and compares time steps, point counts, cells and point arrays with the
formulas of test_series.py. Exit code 77 (ctest SKIP) when pvpython is not installed.
"""
import argparse
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from test_series import FRAMES, count_of_frame, expected_frame  # noqa: E402

ARRAYS = ("position", "velocity", "original_position", "id", "body", "material", "intact_bonds")


def compare(seen, errors):
    times = [expected_frame(frame)["time_s"] for frame in range(FRAMES)]
    if seen["times"] != times:
        errors.append(f"time steps {seen['times']}, expected {times}")
    for frame, step in enumerate(seen["steps"][:FRAMES]):
        n = count_of_frame(frame)
        if (step["points"], step["cells"], step["surface_points"]) != (n, n, n):
            errors.append(f"step {frame}: points/cells/surface points {step['points']}, {step['cells']}, "
                          f"{step['surface_points']}, expected {n} each")
        expected = expected_frame(frame)
        for name in ARRAYS:
            array = step["arrays"].get(name)
            if array is None:
                errors.append(f"step {frame}: no point array {name}")
            elif array["values"] != expected[name]:
                errors.append(f"step {frame}: {name} ({array['type']}) = {array['values']}, "
                              f"expected {expected[name]}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--writer", required=True, help="path of the write_test_series executable")
    parser.add_argument("--pvpython", default=shutil.which("pvpython"), help="pvpython to use")
    args = parser.parse_args()
    if not args.pvpython:
        print("SKIP: pvpython not found")
        return 77
    errors = []
    with tempfile.TemporaryDirectory(prefix="hvisim_paraview_check_") as temp:
        folder = pathlib.Path(temp) / "snapshots"
        subprocess.run([args.writer, str(folder)], check=True)
        command = [args.pvpython, str(HERE / "paraview_read_series.py"), str(folder / "snapshots.xdmf")]
        run = subprocess.run(command, capture_output=True, text=True, timeout=240)
        lines = [line for line in run.stdout.splitlines() if line.startswith("JSON:")]
        if run.returncode != 0 or len(lines) != 1:
            print(run.stdout, run.stderr, sep="\n")
            print(f"FAIL: pvpython exited with {run.returncode}")
            return 1
        seen = json.loads(lines[0][len("JSON:"):])
        compare(seen, errors)
    for error in errors:
        print("FAIL:", error)
    verdict = "ok" if not errors else f"{len(errors)} problem(s)"
    print(f"ParaView read {len(seen['times'])} time steps, points per step "
          f"{[step['points'] for step in seen['steps']]}: {verdict}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
