#!/usr/bin/env python3
"""Checks that two run folders hold the same particle files, dataset by dataset:
every snapshot (the bond rows compared as a set: a distributed run writes each
rank's block of bonds after the previous rank's) and every checkpoint present in
both, with the same attributes but the wall time, and the same XDMF index. The
checkpoint's running statistics come from the energy audit, a sum over ranks that
agrees to round-off only (docs/ARCHITECTURE.md): those agree to 1e-9 relative,
1e-12 absolute; everything else to the bit.
Usage: compare_run_files.py RUN_A RUN_B"""
import pathlib
import sys

import h5py
import numpy as np

UNORDERED = {"bonds"}
IGNORED_ATTRIBUTES = {"wall_time_s"}
AUDIT_ATTRIBUTES = {"initial_energy_J", "initial_px_kg_m_per_s", "initial_py_kg_m_per_s",
                    "initial_pz_kg_m_per_s", "max_energy_drift", "max_momentum_error"}


def as_set_of_rows(values):
    return np.unique(values, axis=0) if values.ndim == 2 and len(values) else values


def compare(file_a, file_b):
    problems = []
    with h5py.File(file_a, "r") as a, h5py.File(file_b, "r") as b:
        if set(a.keys()) != set(b.keys()):
            return [f"{file_a.name}: datasets {sorted(a.keys())} vs {sorted(b.keys())}"]
        for name in a:
            x, y = a[name][()], b[name][()]
            if name in UNORDERED:
                x, y = as_set_of_rows(x), as_set_of_rows(y)
            if x.shape != y.shape or x.dtype != y.dtype or not np.array_equal(x, y):
                problems.append(f"{file_a.name}: dataset {name} differs")
            if dict(a[name].attrs) != dict(b[name].attrs):
                problems.append(f"{file_a.name}: attributes of {name} differ")
        for key in set(a.attrs) | set(b.attrs):
            if key in IGNORED_ATTRIBUTES:
                continue
            if key not in a.attrs or key not in b.attrs:
                problems.append(f"{file_a.name}: attribute {key} is missing from one")
            elif key in AUDIT_ATTRIBUTES:
                if not np.isclose(a.attrs[key], b.attrs[key], rtol=1e-9, atol=1e-12):
                    problems.append(f"{file_a.name}: attribute {key}: {a.attrs[key]} vs {b.attrs[key]}")
            elif not np.array_equal(a.attrs[key], b.attrs[key]):
                problems.append(f"{file_a.name}: attribute {key} differs")
    return problems


def main():
    run_a, run_b = map(pathlib.Path, sys.argv[1:3])
    problems = []
    snapshots = sorted((run_a / "snapshots").glob("snapshot_*.h5"))
    names_b = sorted(p.name for p in (run_b / "snapshots").glob("snapshot_*.h5"))
    if [p.name for p in snapshots] != names_b or not snapshots:
        problems.append(f"snapshot files differ: {[p.name for p in snapshots]} vs {names_b}")
    checkpoints = sorted(set(p.name for p in (run_a / "checkpoints").glob("checkpoint_*.h5"))
                         & set(p.name for p in (run_b / "checkpoints").glob("checkpoint_*.h5")))
    if not checkpoints:
        problems.append("no checkpoint in both runs")
    for path in snapshots:
        problems += compare(path, run_b / "snapshots" / path.name)
    for name in checkpoints:
        problems += compare(run_a / "checkpoints" / name, run_b / "checkpoints" / name)
    index = "snapshots/snapshots.xdmf"
    if (run_a / index).read_text() != (run_b / index).read_text():
        problems.append("the XDMF indices differ")
    leftovers = [p.name for p in run_b.rglob(".*.tmp.*")]
    if leftovers:
        problems.append(f"temporary files left: {leftovers}")
    for problem in problems:
        print("FAIL:", problem)
    print(f"{len(snapshots)} snapshots and {len(checkpoints)} checkpoints compared: "
          f"{'the same' if not problems else 'different'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
