// The frames of a dataset's variable as paths relative to its folder, wherever they are: its
// PNG atlases (`frames`), or, for a variable whose frames are in the Zarr store alone (a grid too
// large for one atlas), its store frames (`store.zarr#NAME/T`, src/shared/zarr/zarrFrames.js).
// The viewer, the scene markup and the tools take them alike.
import { zarrFrameUrl } from '../zarr/zarrFrames.js';

export function variableFrames(dataset, name) {
  const variable = dataset.variables[name];
  if (Array.isArray(variable.frames)) return variable.frames;
  if (!dataset.store)
    throw new Error(`dataset.json: variable "${name}" has no frames and the dataset no store`);
  return (dataset.times ?? []).map((_, t) => zarrFrameUrl(dataset.store.path, name, t));
}

/** Whether a variable's frames are in the store alone (no PNG atlas of it). */
export function storeOnly(dataset, name) {
  return !Array.isArray(dataset.variables[name].frames) && Boolean(dataset.store);
}
