// MPRPlane (x3dom's extension of the Volume Rendering component): one plane of an
// MPRVolumeStyle, the points p of the box's texture space (0..1 on each axis) where
// dot(p, normal) = position. Fields as x3dom has them: enabled (TRUE), normal (0 1 0), position
// (0.5). Canyon normalises the normal (x3dom takes dot(p, n) = position · |n|²).
export function defineMPRPlane(x3dom) {
  return defineClass(
    x3dom.nodeTypes.X3DNode,
    function MPRPlane(context) {
      x3dom.nodeTypes.MPRPlane.superClass.call(this, context);
      this.addField_SFBool(context, 'enabled', true);
      this.addField_SFVec3f(context, 'normal', 0, 1, 0);
      this.addField_SFFloat(context, 'position', 0.5);
    },
    {
      fieldChanged() {
        if (this._nameSpace?.doc) this._nameSpace.doc.needRender = true;
      },
      /** The plane as plain data: { enabled, normal (unit), position }. */
      describePlane() {
        const { x, y, z } = this._vf.normal;
        const length = Math.hypot(x, y, z) || 1;
        return {
          enabled: this._vf.enabled !== false,
          normal: [x / length, y / length, z / length],
          position: Number(this._vf.position),
        };
      },
    },
  );
}
