// The probe's exports as Python reads them: the CSV with pandas.read_csv and the NetCDF with
// xarray.open_dataset, as they are (no options), through the Python the Zarr tests run
// (python/.venv's, else python3 on the PATH). Gives what they saw, or why they cannot run.
import { missingPython, runPython } from '../tools/store/python.js';

const SCRIPT = `
import json, sys
import pandas, xarray
table = pandas.read_csv(sys.argv[1])
ds = xarray.open_dataset(sys.argv[2])
values = lambda array: [None if v != v else float(v) for v in array.values.ravel().tolist()]
print(json.dumps({
  "columns": list(table.columns),
  "rows": len(table),
  "valueKind": table["value"].dtype.kind,
  "missing": int(table["value"].isna().sum()),
  "dims": {name: int(size) for name, size in ds.sizes.items()},
  "coords": sorted(ds.coords),
  "data": sorted(ds.data_vars),
  "time": [str(t) for t in ds["time"].values],
  "z": values(ds["z"]),
  "series": {name: values(ds[name]) for name in ds.data_vars},
  "units": {name: ds[name].attrs.get("units") for name in ds.variables},
}))
`;

/**
 * What pandas and xarray read of `csvFile` and `ncFile`, or { skip: why } without them.
 * @returns {{ skip: string } | { skip: false, read: object }}
 */
export function readWithPython(csvFile, ncFile) {
  // (xarray reads NetCDF-3 through scipy or netCDF4: without either it cannot open the file)
  const missing =
    missingPython(['pandas', 'xarray']) || (missingPython(['scipy']) && missingPython(['netCDF4']));
  if (missing) return { skip: `${missing} (and scipy or netCDF4, for NetCDF-3)` };
  const run = runPython(['-c', SCRIPT, csvFile, ncFile]);
  if (run.status !== 0) throw new Error(`Python could not read the exports:\n${run.stderr}`);
  return { skip: false, read: JSON.parse(run.stdout) };
}
