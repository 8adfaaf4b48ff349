// The files the seed paper's Figure 2 names, made from the sample dataset, beside the page that
// holds the figure's markup as written (public/figure2/index.html): the first temperature and
// wind frames as atlases, a transfer function image, and buildings.x3d fitted to the figure's
// 4 × 4 × 4 volume box (the box's local x, y, z are east, north and up).
import fs from 'node:fs';
import path from 'node:path';
import { writePng } from '../io/pngFile.js';
import { benchTransferFunction } from '../../src/shared/transferFunctions.js';

export const FIGURE2_FOLDER = 'public/figure2';
/** The files writeFigure2Files makes, relative to its folder. */
const FIGURE2_FILES = ['aqm/aqm_frame0.png', 'agm/transferFunction.png', 'buildings.x3d'];

/** Whether the page in `folder` lacks a file it names (a sample made before the page was). */
export function figure2FilesMissing(folder = FIGURE2_FOLDER) {
  return FIGURE2_FILES.some((file) => !fs.existsSync(path.join(folder, file)));
}

export function writeFigure2Files(datasetFolder, folder) {
  const dataset = JSON.parse(fs.readFileSync(path.join(datasetFolder, 'dataset.json'), 'utf8'));
  for (const sub of ['aqm', 'agm']) fs.mkdirSync(path.join(folder, sub), { recursive: true });
  fs.copyFileSync(
    path.join(datasetFolder, dataset.variables.temperature.frames[0]),
    path.join(folder, 'aqm/aqm_frame0.png'),
  );
  if (dataset.variables.wind)
    fs.copyFileSync(
      path.join(datasetFolder, dataset.variables.wind.frames[0]),
      path.join(folder, 'aqm/aqm_wind_frame0.png'),
    );
  writePng(
    path.join(folder, 'agm/transferFunction.png'),
    benchTransferFunction(1, 255, 0.08),
    256,
    1,
    4,
  );
  const size = dataset.grid.dimensions.map((n, a) => n * dataset.grid.spacing[a]);
  const scale = size.map((extent) => 4 / extent);
  const relative = path
    .relative(folder, path.join(datasetFolder, dataset.buildings))
    .split(path.sep)
    .join('/');
  const x3d =
    `<?xml version="1.0" encoding="UTF-8"?>\n<X3D profile='Interchange' version='3.3'><Scene>\n` +
    `<Transform translation='-2 -2 -2' scale='${scale.join(' ')}'><Inline url='${relative}'></Inline></Transform>\n` +
    `</Scene></X3D>\n`;
  fs.writeFileSync(path.join(folder, 'buildings.x3d'), x3d);
}
