// The NetCDF-3 writer of the tools (tools/lib/netcdf3Writer.js), for test fixtures.
export { writeNetcdf3, netcdf3Layout, encodeValues } from '../../tools/lib/netcdf3Writer.js';
