// The NetCDF-3 writer of the tools (tools/fixtures/netcdf3Writer.js), for test fixtures.
export { writeNetcdf3, netcdf3Layout, encodeValues } from '../../tools/fixtures/netcdf3Writer.js';
