// ProjectionVolumeStyle (X3D Volume Rendering component): each ray shows the maximum (type
// "MAX", the default), minimum ("MIN") or average ("AVERAGE") intensity of the voxels it crosses,
// in grey, among the buildings as every Canyon style is; with MAX and intensityThreshold > 0
// (0..1 of the code range), the first local maximum above the threshold (LMIP). Fields and
// defaults as the standard has them; an unknown type is reported and drawn as MAX.
const TYPES = ['MAX', 'MIN', 'AVERAGE'];

export function defineProjectionVolumeStyle(x3dom) {
  return defineClass(
    x3dom.nodeTypes.X3DNode,
    function ProjectionVolumeStyle(context) {
      x3dom.nodeTypes.ProjectionVolumeStyle.superClass.call(this, context);
      this.addField_SFString(context, 'type', 'MAX');
      this.addField_SFFloat(context, 'intensityThreshold', 0);
      this.addField_SFBool(context, 'enabled', true);
    },
    {
      fieldChanged() {
        if (this._nameSpace?.doc) this._nameSpace.doc.needRender = true;
      },
      /** The style as plain data for the renderer. */
      describeStyle() {
        const given = String(this._vf.type).toUpperCase();
        if (!TYPES.includes(given) && this._reported !== given) {
          this._reported = given;
          console.error(
            `Canyon: ProjectionVolumeStyle type="${this._vf.type}" is not one of ${TYPES.join(', ')}; drawn as MAX`,
          );
        }
        const threshold = Math.min(1, Math.max(0, Number(this._vf.intensityThreshold) || 0));
        return {
          kind: 'projection',
          type: TYPES.includes(given) ? given : 'MAX',
          intensityThreshold: threshold,
        };
      },
    },
  );
}
