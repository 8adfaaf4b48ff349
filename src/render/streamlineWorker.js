// The page's streamline worker: decodes a wind atlas, integrates evenly spaced streamlines and
// builds their tubes off the main thread, so the page never freezes; posts the mesh back with
// its buffers transferred.
import { vectorFieldFromAtlas } from '../shared/flow/vectorField.js';
import { computeStreamlines } from '../shared/flow/streamlines.js';
import { tubeMesh } from '../shared/flow/streamlineGeometry.js';
import { layerToHeight, levelFaces } from '../shared/levels.js';

/** Levels in the box's units as metres, for a grid `height` metres tall (its layers' mean × n). */
function metresLevels(levels, height) {
  const scale = height / levelFaces(levels).at(-1);
  return levels.map((level) => level * scale);
}

self.onmessage = ({ data }) => {
  const { id, rgba, layout, range, spacing, boxSize, options, lineWidth, source, levels } = data;
  try {
    const started = performance.now();
    // uneven levels come in the box's units: the field needs them in metres
    const uneven = levels?.length === layout.numberOfSlices ? levels : null;
    const metres = uneven && metresLevels(uneven, spacing[2] * layout.numberOfSlices);
    const field = vectorFieldFromAtlas(rgba, layout, range, spacing, null, metres);
    const result = computeStreamlines(field, options, source);
    const [nx, ny, nz] = field.dimensions;
    // voxel coordinates to the VolumeData's local frame: the box centred on the origin
    const size = [nx, ny, nz];
    const toLocal = ([x, y, z]) => [
      (x / nx - 0.5) * boxSize[0],
      (y / ny - 0.5) * boxSize[1],
      uneven ? layerToHeight(uneven, z) - boxSize[2] / 2 : (z / nz - 0.5) * boxSize[2],
    ];
    // a tube vertex ring every ~1.5 voxels is smooth enough and keeps the mesh small
    const stride = Math.max(1, Math.round(1.5 / result.options.step));
    const lines = result.lines.map((line) => ({
      points: line.points.filter((_, n) => n % stride === 0 || n === line.points.length - 1),
      speeds: line.speeds.filter((_, n) => n % stride === 0 || n === line.speeds.length - 1),
    }));
    const voxelSize = Math.min(...boxSize.map((extent, axis) => extent / size[axis]));
    const meshes = tubeMesh(lines, toLocal, result.range, {
      radius: (lineWidth * voxelSize) / 2,
      sides: 5,
    });
    self.postMessage(
      {
        id,
        meshes,
        lines: result.lines.length,
        range: result.range,
        integrationSeconds: result.seconds,
        seconds: (performance.now() - started) / 1000,
      },
      meshes.flatMap((mesh) => [
        mesh.positions.buffer,
        mesh.normals.buffer,
        mesh.colours.buffer,
        mesh.indices.buffer,
      ]),
    );
  } catch (error) {
    self.postMessage({ id, error: error.message });
  }
};
