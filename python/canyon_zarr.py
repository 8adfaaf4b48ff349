"""to_canyon(ds, path): an xarray Dataset as a Canyon dataset folder with its Zarr v3 store, the
same codes, bricks, levels and metadata as `npm run convert -- --format zarr` writes
(tools/store/, src/shared/dataset/README.md "store"), for data already in Python.

    import xarray as xr
    from canyon_zarr import to_canyon
    ds = xr.open_dataset("run.nc", chunks={})
    to_canyon(ds, "public/datasets/run", wind=("u", "v", "w"))

The values are coded as src/shared/valueEncoding.js codes them (float32 values, code 0 missing,
1..255 over the range, rounded half up), each coarser level reduced as levelReduction.js reduces
(the mean of the valid codes of each 2×2×2 block, in whole numbers, when at least half of the
block's voxels inside the grid are valid), so both write identical codes. dask keeps memory
bounded: a level is computed in blocks, written, and read back for the next one.
"""

import json
import math
import os
import shutil

import dask.array as da
import numpy as np
import zarr
from zarr.codecs import GzipCodec

BRICK = 64
GZIP_LEVEL = 6
STEPS = 254
STORE_FOLDER = "store.zarr"
COORDINATES = ("t", "z", "y", "x")
REDUCTION = (
    "each voxel of level L+1 is the 2×2×2 block of level L it covers: floor((2 × sum + n) / (2n)) "
    "of its n valid codes (per component for a vector, valid where not 0 in every component) when "
    "2n ≥ the block’s voxels inside the grid, else 0 (missing)"
)


def to_canyon(
    ds,
    path,
    *,
    variables=None,
    wind=None,
    derived=True,
    ranges=None,
    dims=None,
    spacing=None,
    origin=None,
    times=None,
    crs=None,
    name=None,
):
    """Writes `ds` as the Canyon dataset folder `path` (new or empty: nothing is replaced).

    variables: the scalars (default: every data variable not in `wind`); wind: the names of the
    u, v (and w) components of the vector "wind", whose speed becomes "wind_speed" unless
    derived=False; ranges: {name: (low, high)} (default the min/max of the values; the wind's
    symmetric); dims: {"t": …, "z": …, "y": …, "x": …}, the dimension names when they are not
    t (or time), z, y, x; spacing, origin: (x, y, z) in metres (default from the coordinates,
    origin the corner of the first cell); times: seconds of each frame (default from the time
    coordinate, else 30 s apart). Returns the dataset.json written.
    """
    wind = list(wind or [])
    ranges = dict(ranges or {})
    axes = _axes(ds, dims)
    names = variables or [n for n in ds.data_vars if n not in wind]
    fields = {n: _field(ds[n], axes) for n in names + wind}
    shape = next(iter(fields.values())).shape
    frames, nz, ny, nx = shape
    encodings = []
    for n in names:
        encodings.append(_encoding(n, "scalar", [fields[n]], ranges.get(n), ds[n].attrs))
    if wind:
        components = [fields[n] for n in wind]
        extent = max(max(abs(v) for v in _data_range(f, n)) for f, n in zip(components, wind))
        range_ = ranges.get("wind", (-extent, extent))
        encodings.append(_encoding("wind", "vector", components, range_, ds[wind[0]].attrs, wind))
        if derived:
            speed = _speed(components)
            encodings.append(
                _encoding("wind_speed", "scalar", [speed], ranges.get("wind_speed"), {}, wind)
            )
    grid = _grid(ds, axes, (nx, ny, nz), spacing, origin, crs)
    times = list(times) if times is not None else _times(ds, axes, frames)
    dataset = _dataset_json(path, name, grid, times, encodings)
    if os.path.exists(path) and (not os.path.isdir(path) or os.listdir(path)):
        raise ValueError(f"to_canyon: {path} exists and is not an empty folder; give a new one")
    # written beside the target and renamed into place when complete, as the converter does
    parent, base = os.path.split(os.path.abspath(path))
    partial = os.path.join(parent, f".{base}.partial-{os.getpid()}")
    shutil.rmtree(partial, ignore_errors=True)
    os.makedirs(partial)
    try:
        _write_store(os.path.join(partial, STORE_FOLDER), dataset, encodings)
        with open(os.path.join(partial, "dataset.json"), "w", encoding="utf-8") as file:
            json.dump(dataset, file, indent=2)
            file.write("\n")
        if os.path.isdir(path):
            os.rmdir(path)
        os.rename(partial, path)
    except BaseException:
        shutil.rmtree(partial, ignore_errors=True)
        raise
    return dataset


# -- the values and their codes -------------------------------------------------------------------


def _axes(ds, dims):
    dims = dict(dims or {})
    present = set(ds.dims)
    dims.setdefault("t", "t" if "t" in present else "time" if "time" in present else None)
    for axis in ("z", "y", "x"):
        dims.setdefault(axis, axis)
        if dims[axis] not in present:
            raise ValueError(f"to_canyon: no dimension {dims[axis]!r} for {axis}; give dims=…")
    return dims


def _field(variable, axes):
    """The variable as a float32 dask array (t, z, y, x); NaN and ±Inf are missing."""
    order = [axes[a] for a in ("t", "z", "y", "x") if axes[a] is not None]
    if set(variable.dims) != set(order):
        raise ValueError(f"to_canyon: {variable.name} has dimensions {variable.dims}, not {order}")
    data = da.asarray(variable.transpose(*order).data).astype(np.float32)
    if axes["t"] is None:
        data = data[None]
    return data.rechunk((1, 2 * BRICK, 2 * BRICK, 2 * BRICK))


def _data_range(field, name):
    finite = da.where(da.isfinite(field), field, np.nan).astype(np.float64)
    low, high = da.compute(da.nanmin(finite), da.nanmax(finite))
    if not math.isfinite(low):
        raise ValueError(f"to_canyon: every value of {name} is missing")
    return float(low), float(high)


def _speed(components):
    """|wind| of the float32 components, computed in float64 and stored as float32 (as Node)."""
    wide = [c.astype(np.float64) for c in components]
    total = wide[0] * wide[0] + wide[1] * wide[1]
    if len(wide) > 2:
        total = total + wide[2] * wide[2]
    return da.sqrt(total).astype(np.float32)


def _encoding(name, kind, fields, range_, attrs, components=None):
    range_ = tuple(float(v) for v in (range_ or _data_range(fields[0], name)))
    return {
        "name": name,
        "kind": kind,
        "fields": fields,
        "range": range_,
        "units": attrs.get("units"),
        "long_name": attrs.get("long_name"),
        "components": components,
    }


def _codes(values, range_):
    """valueEncoding.js's codes: 1 + round((v - low) × 254 / span) clamped, 0 where missing."""
    low, high = range_
    scale = STEPS / (high - low) if high > low else 0.0
    x = (values.astype(np.float64) - low) * scale
    # Math.round: the nearest integer, halves up (numpy rounds halves to even)
    rounded = da.floor(x)
    rounded = rounded + (x - rounded >= 0.5)
    codes = da.clip(1 + rounded, 1, 255)
    return da.where(da.isfinite(values), codes, 0).astype(np.uint8)


def _level0(encoding):
    """The codes (t, z, y, x), or (t, c, z, y, x) for a vector, as a dask array."""
    fields, range_ = encoding["fields"], encoding["range"]
    if encoding["kind"] == "scalar":
        return _codes(fields[0], range_)
    missing = da.zeros(fields[0].shape, dtype=bool, chunks=fields[0].chunks)
    for field in fields:
        missing = missing | ~da.isfinite(field)
    channels = [da.where(missing, 0, _codes(field, range_)) for field in fields]
    if len(fields) == 2:
        zero = _codes(da.zeros_like(fields[0]), range_)
        channels.append(da.where(missing, 0, zero))
    return da.stack(channels, axis=1).astype(np.uint8)


# -- the levels ----------------------------------------------------------------------------------


def reduce_block(codes):
    """One level coarser: a numpy block (…, z, y, x) of codes, a vector's channels on axis -4."""
    vector = codes.ndim == 5
    spatial = codes.shape[-3:]
    pad = [(0, 0)] * (codes.ndim - 3) + [(0, n % 2) for n in spatial]
    padded = np.pad(codes, pad).astype(np.int64)
    inside = np.pad(np.ones(spatial, dtype=np.int64), [(0, n % 2) for n in spatial])
    valid = (padded != 0).any(axis=-4, keepdims=True) if vector else padded != 0
    mz, my, mx = (n // 2 for n in padded.shape[-3:])
    lead = padded.shape[:-3]

    def blocks(a):
        a = a.reshape(a.shape[:-3] + (mz, 2, my, 2, mx, 2))
        return a.sum(axis=(-5, -3, -1))

    n = blocks(np.broadcast_to(valid, padded.shape).astype(np.int64))
    sums = blocks(padded * valid)
    in_grid = blocks(inside)
    safe = np.maximum(n, 1)
    out = np.where(2 * n >= in_grid, (2 * sums + n) // (2 * safe), 0)
    return out.reshape(lead + (mz, my, mx)).astype(np.uint8)


def _coarser(codes):
    """The next level of a dask array of codes: blocks of an even size, reduced each."""
    codes = codes.rechunk(_blocks(codes.ndim == 5))
    chunks = codes.chunks[:-3] + tuple(tuple((c + 1) // 2 for c in axis) for axis in codes.chunks[-3:])
    return da.map_blocks(reduce_block, codes, chunks=chunks, dtype=np.uint8)


def _blocks(vector):
    """dask blocks of one frame, all channels and 2 × 2 × 2 bricks: even, and whole chunks."""
    return (1, *([3] if vector else []), 2 * BRICK, 2 * BRICK, 2 * BRICK)


def _brick_ranges(array):
    """Per brick [min, max] of the valid codes, (t[, c], bz, by, bx, 2), from a written array."""
    shape = array.shape
    bricks = [math.ceil(n / BRICK) for n in shape[-3:]]
    lead = shape[:-3]
    out = np.zeros(tuple(lead) + tuple(bricks) + (2,), dtype=np.uint8)
    for index in np.ndindex(*lead, *bricks):
        head, (bz, by, bx) = index[: len(lead)], index[len(lead) :]
        block = array[
            head + (slice(bz * BRICK, (bz + 1) * BRICK),)
            + (slice(by * BRICK, (by + 1) * BRICK), slice(bx * BRICK, (bx + 1) * BRICK))
        ]
        valid = block[block != 0]
        if valid.size:
            out[index] = (valid.min(), valid.max())
    return out


# -- the store and dataset.json ------------------------------------------------------------------


def _level_dimensions(dimensions, levels):
    result = [tuple(dimensions)]
    while len(result) < levels:
        result.append(tuple((n + 1) // 2 for n in result[-1]))
    return result


def _level_count(dimensions):
    levels, size = 1, list(dimensions)
    while any(n > BRICK for n in size):
        size = [(n + 1) // 2 for n in size]
        levels += 1
    return levels


def _grid(ds, axes, dimensions, spacing, origin, crs):
    if spacing is None or origin is None:
        steps, corners = [], []
        for axis in ("x", "y", "z"):
            values = np.asarray(ds[axes[axis]].values, dtype=np.float64) if axes[axis] in ds.coords else None
            step = float(values[1] - values[0]) if values is not None and values.size > 1 else 1.0
            steps.append(step)
            corners.append(float(values[0]) - step / 2 if values is not None else 0.0)
        spacing = spacing or steps
        origin = origin or corners
    return {
        "dimensions": list(dimensions),
        "spacing": [float(v) for v in spacing],
        "origin": [float(v) for v in origin],
        "crs": crs,
    }


def _times(ds, axes, frames):
    name = axes["t"]
    if name is not None and name in ds.coords and np.issubdtype(ds[name].dtype, np.number):
        values = np.asarray(ds[name].values, dtype=np.float64)
        return [float(v - values[0]) for v in values]
    return [30.0 * t for t in range(frames)]


def _dataset_json(path, name, grid, times, encodings):
    levels = _level_count(grid["dimensions"])
    variables = {}
    for e in encodings:
        variable = {
            "kind": e["kind"],
            "units": e["units"],
            **({"longName": e["long_name"]} if e["long_name"] else {}),
            "range": list(e["range"]),
            "encoding": "uint8" if e["kind"] == "scalar" else "rgb8",
            "missing": 0 if e["kind"] == "scalar" else [0, 0, 0],
            "arrays": [f"{STORE_FOLDER}/{level}/{e['name']}" for level in range(levels)],
            "minmax": [f"{STORE_FOLDER}/{level}/{e['name']}_minmax" for level in range(levels)],
        }
        if e["kind"] == "vector":
            variable["components"] = e["components"]
        if e["name"] == "wind_speed" and e["components"]:
            variable["longName"] = f"wind speed (derived from {', '.join(e['components'])})"
            variable["derivedFrom"] = {"vector": "wind", "quantity": "speed"}
        variables[e["name"]] = variable
    return {
        "format": "canyon-dataset",
        "version": 1,
        "name": name or os.path.basename(os.path.abspath(path)),
        "grid": grid,
        "times": times,
        "store": {
            "path": STORE_FOLDER,
            "format": "zarr-v3",
            "brick": [BRICK, BRICK, BRICK],
            "levels": levels,
        },
        "variables": variables,
        "sources": {e["name"]: "xarray, by python/canyon_zarr.py" for e in encodings},
    }


def _write_store(store, dataset, encodings):
    root = zarr.open_group(store, mode="w", zarr_format=3, attributes=_root_attributes(dataset))
    levels = _level_dimensions(dataset["grid"]["dimensions"], dataset["store"]["levels"])
    for level, size in enumerate(levels):
        group = root.create_group(str(level), attributes={"canyon:level": level})
        _write_coordinates(group, dataset, level, size)
    for e in encodings:
        codes = _level0(e)
        variable = dataset["variables"][e["name"]]
        for level in range(len(levels)):
            array = _write_codes(root[str(level)], e, variable, level, codes)
            ranges = _brick_ranges(array)
            _write_ranges(root[str(level)], e, ranges)
            if level + 1 < len(levels):
                # read back what was written: each level is computed once, in blocks
                codes = _coarser(da.from_zarr(array))
    # every node's metadata in the root's zarr.json, as the converter writes it
    zarr.consolidate_metadata(store)


def _write_codes(group, e, variable, level, codes):
    vector = e["kind"] == "vector"
    low, high = e["range"]
    scale = (high - low) / STEPS
    attributes = {
        **({"units": e["units"]} if e["units"] else {}),
        "long_name": variable.get("longName", e["name"]),
        "scale_factor": scale,
        "add_offset": low - scale,
        "_FillValue": 0,
        "valid_range": [1, 255],
        "canyon:kind": e["kind"],
        "canyon:range": list(e["range"]),
        "canyon:level": level,
        "canyon:reduction": REDUCTION,
        **({"canyon:components": e["components"]} if vector else {}),
        **({"canyon:derivedFrom": variable["derivedFrom"]} if "derivedFrom" in variable else {}),
    }
    array = group.create_array(
        e["name"],
        shape=codes.shape,
        chunks=(1, *([3] if vector else []), BRICK, BRICK, BRICK),
        dtype="uint8",
        fill_value=0,
        compressors=[GzipCodec(level=GZIP_LEVEL)],
        dimension_names=("t", *(["c"] if vector else []), "z", "y", "x"),
        attributes=attributes,
    )
    # whole zarr chunks in each dask block (a vector's 3 channels together): no two blocks
    # write one chunk
    da.store(codes.rechunk(_blocks(vector)), array, lock=False)
    return array


def _write_ranges(group, e, ranges):
    vector = e["kind"] == "vector"
    group.create_array(
        f"{e['name']}_minmax",
        data=ranges,
        chunks=(1, *ranges.shape[1:]),
        compressors=[GzipCodec(level=GZIP_LEVEL)],
        fill_value=0,
        dimension_names=("t", *(["c"] if vector else []), "bz", "by", "bx", "bound"),
        attributes={
            "long_name": f"{e['name']}: smallest and largest valid code of each {BRICK}³ brick "
            "([0, 0]: all missing)",
            "canyon:brick": [BRICK, BRICK, BRICK],
        },
    )


def _write_coordinates(group, dataset, level, size):
    grid = dataset["grid"]
    f = 2**level
    nx, ny, nz = size

    def centres(n, axis):
        return [grid["origin"][axis] + (i + 0.5) * f * grid["spacing"][axis] for i in range(n)]

    axes = {
        "t": (dataset["times"], "s", "time after the first frame"),
        "z": (centres(nz, 2), "m", "height of the voxel centres"),
        "y": (centres(ny, 1), "m", "y (north)"),
        "x": (centres(nx, 0), "m", "x (east)"),
    }
    for name in COORDINATES:
        values, units, long_name = axes[name]
        attributes = {"units": units, "long_name": long_name}
        if name != "t" and grid.get("crs"):
            attributes["crs"] = grid["crs"]
        group.create_array(
            name,
            data=np.asarray(values, dtype="<f8"),
            chunks=(max(1, len(values)),),
            compressors=None,
            dimension_names=(name,),
            attributes=attributes,
        )


def _root_attributes(dataset):
    grid, times, store = dataset["grid"], dataset["times"], dataset["store"]
    dx, dy, dz = grid["spacing"]
    ox, oy, oz = grid["origin"]
    dt = times[1] - times[0] if len(times) > 1 else 1
    multiscales = []
    for name, variable in dataset["variables"].items():
        vector = variable["kind"] == "vector"
        datasets = []
        for level, array in enumerate(variable["arrays"]):
            f = 2**level
            datasets.append(
                {
                    "path": array[len(store["path"]) + 1 :],
                    "coordinateTransformations": [
                        {"type": "scale", "scale": [dt, *([1] if vector else []), dz * f, dy * f, dx * f]},
                        {
                            "type": "translation",
                            "translation": [
                                times[0] if times else 0,
                                *([0] if vector else []),
                                oz + dz * f / 2,
                                oy + dy * f / 2,
                                ox + dx * f / 2,
                            ],
                        },
                    ],
                }
            )
        multiscales.append(
            {
                "name": name,
                "axes": [
                    {"name": "t", "type": "time", "unit": "second"},
                    *([{"name": "c", "type": "channel"}] if vector else []),
                    {"name": "z", "type": "space", "unit": "meter"},
                    {"name": "y", "type": "space", "unit": "meter"},
                    {"name": "x", "type": "space", "unit": "meter"},
                ],
                "datasets": datasets,
                "type": "mean of the valid codes of each 2×2×2 block (see canyon:reduction)",
            }
        )
    return {
        "ome": {"version": "0.5", "multiscales": multiscales},
        "canyon": {
            "format": "canyon-store",
            "version": 1,
            "brick": store["brick"],
            "levels": store["levels"],
            "reduction": REDUCTION,
            "times": times,
            "grid": grid,
        },
    }
