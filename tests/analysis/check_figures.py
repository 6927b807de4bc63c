#!/usr/bin/env python3
"""Runs scripts/figures/make_figures.py on a small synthetic run (a plate with a hole and a
debris cloud, written here with h5py in the snapshot layout) and checks that every picture is a
valid PNG of sensible size (PNG signature, IHDR chunk, 200..6000 pixels a side).
Exit 0 on success, 1 on failure, 77 (skip) without matplotlib/h5py/numpy."""
import argparse
import json
import pathlib
import struct
import subprocess
import sys
import tempfile
import zlib

try:
    import h5py
    import matplotlib  # noqa: F401
    import numpy as np
except ImportError as error:
    print(f"SKIP: {error}")
    sys.exit(77)

R0 = 1e-4
EXPECTED = ["radiograph_000000.png", "radiograph_000001.png", "radiograph_origin.png", "bumper_front.png",
            "fragment_distribution.png", "cloud_history.png", "energy.png"]


def write_run(run):
    h = R0 / np.sqrt(2)
    grid = np.arange(-30, 31) * h
    x, y = np.meshgrid(grid, grid)
    plate = []
    for layer in range(3):
        keep = ((np.round(x / h) + np.round(y / h) + layer) % 2 == 0) & (np.hypot(x, y) > 1e-3)
        plate.append(np.column_stack([x[keep], y[keep], np.full(keep.sum(), (layer + 0.5) * h)]))
    plate = np.vstack(plate)
    rng = np.random.default_rng(1)
    n = 500
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1)[:, None]
    (run / "snapshots").mkdir(parents=True)
    for frame, t in enumerate((0.0, 1e-6)):
        cloud0 = np.array([0, 0, -1e-3]) + 0.3e-3 * u
        vel_cloud = np.array([0, 0, 5000.0]) + 800.0 * u
        cloud = cloud0 + vel_cloud * t + (np.array([0, 0, 1e-3]) if t > 0 else 0)
        pos = np.vstack([cloud, plate])
        vel = np.vstack([vel_cloud, np.zeros_like(plate)])
        orig = np.vstack([cloud0, plate])
        body = np.concatenate([np.zeros(n, np.int32), np.ones(len(plate), np.int32)])
        with h5py.File(run / "snapshots" / f"snapshot_{frame:06d}.h5", "w") as f:
            f["position"], f["velocity"], f["original_position"] = pos, vel, orig
            f["id"] = np.arange(len(pos), dtype=np.uint64)
            f["body"], f["material"] = body, np.zeros(len(pos), np.int32)
            f["intact_bonds"] = np.full(len(pos), 12 - 2 * frame, np.int32)
            f["bonds"] = np.zeros((0, 2), np.uint32)
            f.attrs["time_s"], f.attrs["step"] = t, frame
            f.attrs["body_names"] = ["projectile", "plate1"]
            f.attrs["material_names"] = ["Al6061-T6"]
            f.attrs["material_mass_kg"] = np.array([1e-8])
    (run / "scenario.resolved.toml").write_text(
        "[projectile]\nspeed = 5000.0\ndiameter = 0.001\n[derived]\nspacing_m = 0.0001\n"
        "[[derived.bodies]]\nname = 'projectile'\n"
        f"[[derived.bodies]]\nname = 'plate1'\nfront_z_m = 0.0\nmodelled_thickness_m = {3 * h}\n"
        "[[derived.materials]]\nmaterial = 'Al6061-T6'\nparticle_mass_kg = 1e-8\n")
    (run / "energy.csv").write_text("time_s,kinetic_J,pair_J,bond_J,broken_J,total_J\n0,1,0,0,0,1\n"
                                    "1e-6,0.9,0.05,0,0.05,1\n")
    (run / "cloud.csv").write_text(
        "time_s,leading_edge_position_m,leading_edge_velocity_m_s,radial_extent_m,"
        "radial_expansion_velocity_m_s,"
        "com_velocity_z_m_s,fragments\n0,0,0,0,0,0,0\n1e-6,0.0053,5800,0.0011,800,5000,500\n")
    (run / "fragments.csv").write_text("rank,particles,mass_kg,diameter_m\n0,3000,3e-5,0.003\n1,2,2e-8,1e-4\n"
                                       "2,1,1e-8,8e-5\n")
    (run / "analysis.json").write_text(json.dumps({
        "time_s": 1e-6, "impact": {"speed_m_s": 5000.0, "projectile_diameter_m": 1e-3},
        "fragments": {"definition": "bonds"},
        "bumper_hole": {"front": {"found": True, "centre_m": [0, 0], "diameter_m": 2e-3, "min_extent_m": 2e-3,
                                  "max_extent_m": 2e-3}, "rear_diameter_m": 2e-3}}))


def png_size(path):
    data = path.read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        raise ValueError("not a PNG")
    length = struct.unpack(">I", data[8:12])[0]
    if zlib.crc32(data[12:16 + length]) != struct.unpack(">I", data[16 + length:20 + length])[0]:
        raise ValueError("bad IHDR checksum")
    if not data.endswith(b"IEND\xaeB`\x82"):
        raise ValueError("truncated (no IEND)")
    return struct.unpack(">II", data[16:24])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--script", required=True)
    args = ap.parse_args()
    run = pathlib.Path(tempfile.mkdtemp(prefix="hvisim_figures_")) / "run"
    write_run(run)
    subprocess.run([sys.executable, args.script, str(run)], check=True)
    failures = 0
    for name in EXPECTED:
        path = run / "figures" / name
        try:
            width, height = png_size(path)
            ok = 200 <= width <= 6000 and 200 <= height <= 6000
            print(("ok   " if ok else "FAIL ") + f"{name}: {width} x {height}")
        except (OSError, ValueError) as error:
            ok = False
            print(f"FAIL {name}: {error}")
        failures += not ok
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
