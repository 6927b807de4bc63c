#!/usr/bin/env python3
"""Acceptance scene of the engine (examples/small_perforation.toml): a 3 mm Al sphere
through a 0.6 mm Al plate at 5 km/s, 0.15 mm spacing, 4 us.

Runs hvisim, then checks from summary.json and the last snapshot (read with h5py):
  energy drift <= 1e-3, momentum error <= 1e-9, bonds broke,
  perforation: more than half of the projectile's particles are behind the plate's
  rear face, and no plate particle is left within half a projectile radius of the
  shot line inside the plate;
  analysis (analysis.json, written by the run): the bumper hole is larger than the
  projectile, the debris cloud's leading edge moves at 0.7-1.05 x the impact speed,
  and the fragments' masses add up to the total.
Exit 0 on success, 1 on failure, 77 (skip) without h5py.
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile
import tomllib

try:
    import h5py
    import numpy as np
except ImportError:
    print("h5py/numpy not available: skipped")
    sys.exit(77)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hvisim", required=True)
    ap.add_argument("--scenario", required=True)
    args = ap.parse_args()

    out = pathlib.Path(tempfile.mkdtemp(prefix="hvisim_acceptance_"))
    subprocess.run([args.hvisim, "run", args.scenario, "-o", str(out), "-q"], check=True)
    summary = json.loads((out / "summary.json").read_text())
    resolved = tomllib.loads((out / "scenario.resolved.toml").read_text())
    derived = resolved["derived"]
    plate = next(b for b in derived["bodies"] if b["name"] == "plate1")
    rear_z = plate["front_z_m"] + plate["modelled_thickness_m"]
    radius = 0.5 * resolved["projectile"]["diameter"]
    r0 = derived["spacing_m"]

    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    drift, dp = summary["energy_max_relative_drift"], summary["momentum_relative_error"]
    check(drift <= 1e-3, f"energy drift {drift:.3e} <= 1e-3")
    check(dp <= 1e-9, f"momentum error {dp:.3e} <= 1e-9")
    check(summary["bonds_broken"] > 0, f"{summary['bonds_broken']} of {summary['bonds_initial']} bonds broke")

    last = sorted((out / "snapshots").glob("snapshot_*.h5"))[-1]
    with h5py.File(last, "r") as f:
        pos = f["position"][...]
        body = f["body"][...]
    proj = pos[body == 0]
    behind = np.mean(proj[:, 2] > rear_z)
    check(behind > 0.5, f"{behind:.0%} of the projectile is behind the plate's rear face")
    plate_pos = pos[body == 1]
    in_band = (plate_pos[:, 2] > plate["front_z_m"] - r0) & (plate_pos[:, 2] < rear_z + r0)
    near_axis = np.hypot(plate_pos[:, 0], plate_pos[:, 1]) < 0.5 * radius
    left = int(np.sum(in_band & near_axis))
    check(left == 0, f"{left} plate particles left in the hole (within R/2 of the shot line)")
    analysis = json.loads((out / "analysis.json").read_text())
    hole = analysis["bumper_hole"]["diameter_m"]
    check(hole > 2 * radius, f"bumper hole {hole * 1e3:.2f} mm > projectile diameter {2 * radius * 1e3:.2f} mm")
    speed = resolved["projectile"]["speed"]
    front = analysis["debris_cloud"]["leading_edge_velocity_m_s"] / speed
    check(0.7 <= front <= 1.05, f"leading edge at {front:.3f} x the impact speed (0.7-1.05)")
    masses = analysis["mass_check"]
    check(abs(masses["fragments_sum_kg"] - masses["total_kg"]) <= 1e-9 * masses["total_kg"],
          "fragment masses add up to the total")
    print(f"particle-steps/s: {summary['particle_steps_per_second']:.3g} on {summary['threads']} threads")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
