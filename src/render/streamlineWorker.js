// The page's streamline worker: decodes a wind atlas, integrates evenly spaced streamlines and
// builds their tubes off the main thread, so the page never freezes; posts the mesh back with
// its buffers transferred.
import { vectorFieldFromAtlas } from '../shared/flow/vectorField.js';
import { computeStreamlines } from '../shared/flow/streamlines.js';
import { tubeMesh } from '../shared/flow/streamlineGeometry.js';

self.onmessage = ({ data }) => {
  const { id, rgba, layout, range, spacing, boxSize, options, lineWidth, source } = data;
  try {
    const started = performance.now();
    const field = vectorFieldFromAtlas(rgba, layout, range, spacing);
    const result = computeStreamlines(field, options, source);
    const [nx, ny, nz] = field.dimensions;
    // voxel coordinates to the VolumeData's local frame: the box centred on the origin
    const size = [nx, ny, nz];
    const toLocal = (point) =>
      point.map((value, axis) => (value / size[axis] - 0.5) * boxSize[axis]);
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
