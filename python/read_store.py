"""Reads a Canyon dataset's Zarr store with zarr-python (and xarray when installed) as any user
would, and writes what it found for the tests to compare with the Node side:

    python read_store.py DATASET_FOLDER OUT_FOLDER

OUT_FOLDER gets, per variable and level, the codes (`<name>.<level>.u8`) and the brick ranges
(`<name>_minmax.<level>.u8`) as raw bytes in C order, and report.json: each array's shape, dtype,
dimension names and attributes, the root group's attributes, and what xarray decodes (the values
of one row of each scalar at level 0, and the coordinates), or why xarray was not used.
"""

import json
import math
import os
import sys

import numpy as np
import zarr


def read_arrays(folder, dataset, out):
    """Every array the dataset names, through zarr-python, into raw files; their metadata."""
    arrays = {}
    for name, variable in dataset["variables"].items():
        for field in ("arrays", "minmax"):
            for level, path in enumerate(variable[field]):
                array = zarr.open_array(os.path.join(folder, path), mode="r")
                codes = np.ascontiguousarray(array[...])
                suffix = "_minmax" if field == "minmax" else ""
                codes.tofile(os.path.join(out, f"{name}{suffix}.{level}.u8"))
                arrays[path] = {
                    "shape": list(array.shape),
                    "dtype": str(array.dtype),
                    "chunks": list(array.chunks),
                    "dimension_names": list(array.metadata.dimension_names or []),
                    "attributes": dict(array.attrs),
                }
    return arrays


def read_xarray(store, dataset):
    """What xarray makes of level 0: decoded values of one row per scalar, the coordinates."""
    try:
        import xarray as xr
    except ImportError as error:
        return {"skipped": f"xarray is not installed ({error})"}
    # through the consolidated metadata in the root's zarr.json (xarray's default)
    level = xr.open_zarr(store, group="0")
    rows = {}
    for name, variable in dataset["variables"].items():
        if variable["kind"] != "scalar":
            continue
        values = level[name].isel(t=0, z=0, y=0).values.astype(float)
        rows[name] = [None if math.isnan(v) else float(v) for v in values]
    return {
        "dims": {key: int(size) for key, size in level.sizes.items()},
        "rows": rows,
        "coords": {key: level[key].values.tolist() for key in ("t", "z", "y", "x")},
        "vector_dims": {
            name: list(level[name].dims)
            for name, variable in dataset["variables"].items()
            if variable["kind"] == "vector"
        },
    }


def main(folder, out):
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(folder, "dataset.json"), encoding="utf-8") as file:
        dataset = json.load(file)
    store = os.path.join(folder, dataset["store"]["path"])
    root = zarr.open_group(store, mode="r")
    report = {
        "zarr": zarr.__version__,
        "root": dict(root.attrs),
        "arrays": read_arrays(folder, dataset, out),
        "xarray": read_xarray(store, dataset),
    }
    with open(os.path.join(out, "report.json"), "w", encoding="utf-8") as file:
        json.dump(report, file, indent=1)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: python read_store.py DATASET_FOLDER OUT_FOLDER")
    main(sys.argv[1], sys.argv[2])
