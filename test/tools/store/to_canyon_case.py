"""The Python half of convertZarrToCanyon.test.js: the test's raw float32 fields as an xarray
Dataset, written with to_canyon() on the grid and times the Node converter found.

    python to_canyon_case.py SPEC.json

SPEC: {"out", "dimensions": [nx, ny, nz], "frames", "fields": {name: raw file (t, z, y, x)},
"wind": [u, v, w], "spacing", "origin", "times"}.
"""

import json
import os
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "python"))
from canyon_zarr import to_canyon  # noqa: E402


def main(spec_file):
    with open(spec_file, encoding="utf-8") as file:
        spec = json.load(file)
    nx, ny, nz = spec["dimensions"]
    shape = (spec["frames"], nz, ny, nx)
    data = {
        name: (("t", "z", "y", "x"), np.fromfile(raw, dtype="<f4").reshape(shape))
        for name, raw in spec["fields"].items()
    }
    # dask chunks of the user's choosing: to_canyon rechunks to its bricks
    ds = xr.Dataset(data).chunk({"t": 1, "z": 3, "y": 50, "x": 50})
    to_canyon(
        ds,
        spec["out"],
        variables=[n for n in spec["fields"] if n not in spec["wind"]],
        wind=spec["wind"],
        spacing=spec["spacing"],
        origin=spec["origin"],
        times=spec["times"],
    )


if __name__ == "__main__":
    main(sys.argv[1])
