// Worker thread of the sample generator: computes the fields of one frame and writes them as
// EULAG-style text dumps (one file per variable): compact fixed decimals for the sample, Fortran
// E15.7 columns for the benchmark.
import path from 'node:path';
import { parentPort } from 'node:worker_threads';
import { generateDistrict, rasterizeDistrict } from './district.js';
import { prepareDistrict, sampleFields } from './fields.js';
import { writeEulagDump } from '../fixtures/eulagWriter.js';

let district = null;

parentPort.on(
  'message',
  ({ grid, seed, frame, seconds, folder, format = 'fixed', variables = null }) => {
    try {
      if (!district) {
        const size = grid.dimensions.map((n, a) => n * grid.spacing[a]);
        const { mask, roof } = rasterizeDistrict(generateDistrict({ size, seed }), grid);
        district = prepareDistrict(mask, roof, grid);
      }
      const fields = sampleFields(district, seconds);
      const name = String(frame).padStart(3, '0');
      const files = [];
      for (const [variable, values] of Object.entries(fields)) {
        if (variables && !variables.includes(variable)) continue;
        const file = path.join(folder, `${variable}_${name}.txt`);
        writeEulagDump(file, values, grid, { format, decimals: 3 });
        files.push(file);
      }
      parentPort.postMessage({ result: { files } });
    } catch (error) {
      parentPort.postMessage({ error: { message: error.message, stack: error.stack } });
    }
  },
);
