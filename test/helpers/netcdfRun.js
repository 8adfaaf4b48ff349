// Small NetCDF files for the converter's tests, declared as a test thinks of them: axes (each a
// dimension and, but for a bare length, its coordinate variable, in the file's order) and the
// variables on them; and the converter run on them, as udalesRun.js and envimetRun.js do for
// their formats.
import fs from 'node:fs';
import { writeNetcdf3 } from './netcdf3Writer.js';
import { runTool } from './runTool.js';

/** An axis of `values` whose coordinate variable has these attributes (its units) and type. */
export const axis = (values, attributes = {}, type = 'double') => ({ values, attributes, type });

/**
 * Writes `file` from writeNetcdf3's spec, its `axes` ({ name: values, axis(…) or a length })
 * after its `dimensions`: each a dimension of that name and, unless a bare length, a coordinate
 * variable (double with no attributes, unless `axis` says) before `variables`. Returns `file`.
 */
export function writeNetcdfFile(file, { axes = {}, dimensions = {}, variables = [], ...spec }) {
  const declared = Object.entries(axes).map(([name, given]) => [
    name,
    Array.isArray(given) || ArrayBuffer.isView(given) ? axis(given) : given,
  ]);
  const bytes = writeNetcdf3({
    ...spec,
    dimensions: {
      ...dimensions,
      ...Object.fromEntries(declared.map(([name, given]) => [name, given.values?.length ?? given])),
    },
    variables: [
      ...declared
        .filter(([, given]) => typeof given !== 'number')
        .map(([name, { values, attributes, type }]) => ({
          name,
          dimensions: [name],
          type,
          attributes,
          data: values,
        })),
      ...variables,
    ],
  });
  fs.writeFileSync(file, bytes);
  return file;
}

/** `--var NAME=FILE:NAME` for each name: variables of one file as the converter is given them. */
export const fileVariables = (file, names) =>
  names.flatMap((name) => ['--var', `${name}=${file}:${name}`]);

/** The converter run quietly into `out` on `args`: its exit code and output (runTool's). */
export const convert = (out, ...args) =>
  runTool('tools/convert.js', ['--quiet', '--out', out, ...args]);
