#!/usr/bin/env python3
"""Checks the snapshot format with h5py and numpy, independently of the C++ reader code.

Runs write_test_series into a temporary folder, then checks every snapshot_NNNNNN.h5 (shapes,
dtypes, values bit for bit against the formulas of test_series.hpp, "units" attributes, root
attributes) and parses snapshots.xdmf with xml.etree, checking that every referenced HDF5 file
and dataset exists with the declared dimensions and number type. Exit code 77 (ctest SKIP) when
h5py or numpy is missing.
"""
import argparse
import pathlib
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

try:
    import h5py
    import numpy as np
except ImportError as error:
    print(f"SKIP: {error}")
    sys.exit(77)

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from test_series import BODY_NAMES, FRAMES, MATERIAL_NAMES, count_of_frame, expected_frame  # noqa: E402

UNITS = {"position": "m", "velocity": "m/s", "original_position": "m",
         "id": "1", "body": "1", "material": "1", "intact_bonds": "1", "vertex_index": "1"}
DTYPES = {"position": "<f8", "velocity": "<f8", "original_position": "<f8",
          "id": "<u8", "body": "<i4", "material": "<i4", "intact_bonds": "<i4", "vertex_index": "<i8"}
# (NumberType, Precision) -> stored dtypes it may read. "Int 8" for the uint64 id is deliberate:
# ParaView reads "UInt 8" as 32-bit (see snapshot_writer.cpp).
XDMF_TYPES = {("Float", "8"): {"<f8"}, ("Int", "8"): {"<i8", "<u8"}, ("Int", "4"): {"<i4"}}


def expected_arrays(frame):
    """test_series.expected_frame as numpy arrays of the stored dtypes."""
    return {name: np.array(value, dtype=DTYPES[name]) if name in DTYPES else value
            for name, value in expected_frame(frame).items()}


def as_str(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def check_h5(path, frame, errors):
    expected = expected_arrays(frame)
    n = count_of_frame(frame)
    with h5py.File(path, "r") as h5:
        for name, dtype in DTYPES.items():
            if name not in h5:
                errors.append(f"{path.name}: no dataset {name}")
                continue
            data = h5[name]
            shape = (n, 3) if name in ("position", "velocity", "original_position") else (n,)
            if data.shape != shape or data.dtype != np.dtype(dtype):
                errors.append(f"{path.name}:/{name}: {data.shape} {data.dtype}, expected {shape} {dtype}")
                continue
            values = data[()]
            if values.tobytes() != expected[name].tobytes():
                errors.append(f"{path.name}:/{name}: values differ: {values} vs {expected[name]}")
            units = as_str(data.attrs.get("units", "<missing>"))
            if units != UNITS[name]:
                errors.append(f"{path.name}:/{name}: units {units!r}, expected {UNITS[name]!r}")
        attrs = h5.attrs
        if float(attrs["time_s"]).hex() != expected["time_s"].hex():
            errors.append(f"{path.name}: time_s {attrs['time_s']!r}, expected {expected['time_s']!r}")
        if int(attrs["step"]) != expected["step"]:
            errors.append(f"{path.name}: step {attrs['step']}, expected {expected['step']}")
        if as_str(attrs["format"]) != "hvisim-snapshot" or int(attrs["format_version"]) != 1:
            errors.append(f"{path.name}: format {attrs['format']!r} version {attrs['format_version']!r}")
        for key, names in (("body_names", BODY_NAMES), ("material_names", MATERIAL_NAMES)):
            if [as_str(v) for v in attrs[key]] != names:
                errors.append(f"{path.name}: {key} {list(attrs[key])!r}, expected {names!r}")


def check_data_item(folder, item, errors):
    """Checks one <DataItem Format="HDF">file:/dataset</DataItem> against the file it names."""
    if item.get("Format") != "HDF":
        errors.append(f"DataItem is not HDF: {item.attrib}")
        return None
    file_name, _, dataset = item.text.strip().partition(":")
    path = folder / file_name
    if not path.is_file():
        errors.append(f"XDMF references missing file {file_name}")
        return None
    dims = tuple(int(v) for v in item.get("Dimensions").split())
    dtypes = XDMF_TYPES.get((item.get("NumberType"), item.get("Precision")), set())
    with h5py.File(path, "r") as h5:
        if dataset not in h5:
            errors.append(f"XDMF references missing dataset {file_name}:{dataset}")
            return None
        data = h5[dataset]
        if data.shape != dims or data.dtype.str not in dtypes:
            errors.append(f"{file_name}:{dataset}: {data.shape} {data.dtype}, XDMF says {dims} {item.attrib}")
    return dims


def check_xdmf(folder, errors):
    root = ET.parse(folder / "snapshots.xdmf").getroot()
    if root.tag != "Xdmf" or root.get("Version") != "3.0":
        errors.append(f"root {root.tag} {root.attrib}")
    collection = root.find("Domain/Grid")
    if collection is None or collection.get("GridType") != "Collection" \
            or collection.get("CollectionType") != "Temporal":
        errors.append("no temporal collection in Domain")
        return
    grids = collection.findall("Grid")
    if len(grids) != FRAMES:
        errors.append(f"{len(grids)} grids, expected {FRAMES}")
    for frame, grid in enumerate(grids):
        n = count_of_frame(frame)
        time = float(grid.find("Time").get("Value"))
        if time.hex() != expected_frame(frame)["time_s"].hex():
            errors.append(f"grid {frame}: Time {time!r}")
        topology = grid.find("Topology")
        if topology.get("TopologyType") != "Polyvertex" or int(topology.get("NumberOfElements")) != n \
                or check_data_item(folder, topology.find("DataItem"), errors) != (n,):
            errors.append(f"grid {frame}: topology {topology.attrib}")
        geometry = grid.find("Geometry")
        if geometry.get("GeometryType") != "XYZ" \
                or check_data_item(folder, geometry.find("DataItem"), errors) != (n, 3):
            errors.append(f"grid {frame}: geometry {geometry.attrib}")
        attributes = {a.get("Name"): a for a in grid.findall("Attribute")}
        if set(attributes) != set(DTYPES) - {"position", "vertex_index"}:
            errors.append(f"grid {frame}: attributes {sorted(attributes)}")
        for name, attribute in attributes.items():
            vector = name in ("velocity", "original_position")
            dims = check_data_item(folder, attribute.find("DataItem"), errors)
            if attribute.get("Center") != "Node" or dims != ((n, 3) if vector else (n,)) \
                    or attribute.get("AttributeType") != ("Vector" if vector else "Scalar"):
                errors.append(f"grid {frame}: attribute {name} {attribute.attrib}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--writer", required=True, help="path of the write_test_series executable")
    args = parser.parse_args()
    errors = []
    with tempfile.TemporaryDirectory(prefix="hvisim_snapshot_check_") as temp:
        folder = pathlib.Path(temp) / "snapshots"
        subprocess.run([args.writer, str(folder)], check=True)
        names = sorted(p.name for p in folder.iterdir())
        expected_names = [f"snapshot_{k:06d}.h5" for k in range(FRAMES)] + ["snapshots.xdmf"]
        if names != expected_names:
            errors.append(f"folder holds {names}, expected {expected_names}")
        for frame in range(FRAMES):
            check_h5(folder / f"snapshot_{frame:06d}.h5", frame, errors)
        check_xdmf(folder, errors)
    for error in errors:
        print("FAIL:", error)
    print("snapshot format: ok" if not errors else f"snapshot format: {len(errors)} problem(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
