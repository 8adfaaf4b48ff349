#!/usr/bin/env node
// npm run difference -- --out DIR A B : the scenario difference A − B of two datasets on one grid.
import { parseArgs } from 'node:util';
import { pathToFileURL } from 'node:url';
import { differenceDataset } from './convert/differenceDataset.js';
import { InputError } from './support/InputError.js';
import { OutputFolder } from './io/OutputFolder.js';

export const HELP = `Usage: npm run difference -- --out DIR [--name TEXT] A B

Writes the dataset A − B: for every scalar variable A and B share, frame by frame, the value of A
less the value of B, coded over a range symmetric about zero (0 in the middle of the colours).
A and B are dataset folders of one grid and the same frames (the same run with another scenario:
a green roof, a new building); a voxel missing in either is missing. A's buildings are the
dataset's; B's travel beside them (buildings-b.x3d).

Options
  --out DIR      the dataset folder to write (absent, empty or an earlier Canyon dataset)
  --name TEXT    its name (default "A's name − B's name")
  --quiet        no summary
  --help         this text
`;

export function main(argv) {
  for (const signal of ['SIGINT', 'SIGTERM', 'SIGHUP'])
    process.once(signal, () => {
      OutputFolder.discardAllSync();
      process.stderr.write(`\ninterrupted: nothing was written (${signal})\n`);
      process.exit(130);
    });
  try {
    let parsed;
    try {
      parsed = parseArgs({
        args: argv,
        allowPositionals: true,
        options: {
          out: { type: 'string' },
          name: { type: 'string' },
          quiet: { type: 'boolean', default: false },
          help: { type: 'boolean', default: false },
        },
      });
    } catch (error) {
      throw new InputError(`${error.message}; see --help`);
    }
    const { values, positionals } = parsed;
    if (values.help) {
      process.stdout.write(HELP);
      return 0;
    }
    if (!values.out || positionals.length !== 2)
      throw new InputError('give --out DIR and the two datasets A B; see --help');
    const [a, b] = positionals;
    const log = values.quiet ? () => {} : (line) => process.stdout.write(`${line}\n`);
    differenceDataset({ out: values.out, a, b, name: values.name }, { log });
    log(`wrote ${values.out}: ${a} − ${b}`);
    return 0;
  } catch (error) {
    process.stderr.write(
      `error: ${error.name === 'InputError' ? error.message : (error.stack ?? error.message)}\n`,
    );
    return 1;
  }
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exitCode = main(process.argv.slice(2));
}
