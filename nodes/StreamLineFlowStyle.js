// StreamLineFlowStyle: the seed paper's proposed style for a VolumeData whose voxels are the wind
// atlas (rgb8): streamlines integrated in the page (in a worker) from the current frame, evenly
// spaced, coloured by speed, drawn as tubes among the buildings. Fields: seeding (plane, grid,
// random), count, height (metres, for plane seeding), step and maxLength (voxels), direction
// (forward, backward, both), separation (voxels), maxLines, lineWidth (voxels), speedRange (m/s;
// 0 0 picks it from the lines), points (seeds for seeding "list", metres from the grid origin).
// Defaults are the converter's (--streamlines), with fewer lines for the page.
import { STREAMLINE_DEFAULTS } from '../src/shared/flow/streamlineOptions.js';

export function defineStreamLineFlowStyle(x3dom) {
  return defineClass(
    x3dom.nodeTypes.X3DNode,
    function StreamLineFlowStyle(context) {
      x3dom.nodeTypes.StreamLineFlowStyle.superClass.call(this, context);
      const d = STREAMLINE_DEFAULTS;
      this.addField_SFString(context, 'seeding', d.seeding);
      this.addField_SFInt32(context, 'count', 150);
      this.addField_SFFloat(context, 'height', d.height);
      this.addField_SFFloat(context, 'step', d.step);
      this.addField_SFFloat(context, 'maxLength', 300);
      this.addField_SFString(context, 'direction', d.direction);
      this.addField_SFFloat(context, 'separation', 8);
      this.addField_SFInt32(context, 'maxLines', 150);
      this.addField_SFFloat(context, 'lineWidth', 0.6);
      this.addField_SFVec2f(context, 'speedRange', 0, 0);
      // seeding "list": the seeds, in metres east, north, up from the grid origin
      this.addField_MFVec3f(context, 'points', []);
      this.addField_SFBool(context, 'enabled', true);
    },
    {
      fieldChanged() {
        if (this._nameSpace?.doc) this._nameSpace.doc.needRender = true;
      },
      /** The style as plain data for the renderer. */
      describeStyle() {
        const v = this._vf;
        return {
          kind: 'streamlines',
          options: {
            seeding: v.seeding,
            count: v.count,
            height: v.height,
            step: v.step,
            maxLength: v.maxLength,
            direction: v.direction,
            separation: v.separation,
            maxLines: v.maxLines,
            ...(v.speedRange.y > v.speedRange.x
              ? { speedRange: [v.speedRange.x, v.speedRange.y] }
              : {}),
            ...(v.seeding === 'list'
              ? { points: Array.from(v.points, (p) => [p.x, p.y, p.z]) }
              : {}),
          },
          lineWidth: v.lineWidth,
        };
      },
    },
  );
}
