// A NetCDF file's header as `ncdump -h` prints it, from the project's reader: the exports' tests
// show it when they fail, and it is how to look at an exported file without the netCDF tools.
import { openNetcdf3 } from '../../tools/formats/netcdf/netcdf3File.js';

/** The header of a classic NetCDF file as text, in ncdump -h's layout. */
export function netcdfHeader(file) {
  const netcdf = openNetcdf3(file);
  try {
    const attribute = (value) =>
      typeof value === 'string' ? JSON.stringify(value) : [value].flat().join(', ');
    const lines = [`netcdf ${file.split('/').pop().replace(/\.nc$/, '')} {`, 'dimensions:'];
    for (const [name, size] of netcdf.dimensions) lines.push(`\t${name} = ${size} ;`);
    lines.push('variables:');
    for (const variable of netcdf.variables.values()) {
      const shape = variable.dimensions.length ? `(${variable.dimensions.join(', ')})` : '';
      lines.push(`\t${variable.type} ${variable.name}${shape} ;`);
      for (const [key, value] of Object.entries(variable.attributes))
        lines.push(`\t\t${variable.name}:${key} = ${attribute(value)} ;`);
    }
    lines.push('', '// global attributes:');
    for (const [key, value] of Object.entries(netcdf.attributes))
      lines.push(`\t\t:${key} = ${attribute(value)} ;`);
    return `${lines.join('\n')}\n}\n`;
  } finally {
    netcdf.close();
  }
}
