// The scene's lights for the shading styles, in a volume's model coordinates: x3dom's lights that
// are on (DirectionalLight, PointLight, SpotLight, each under its own transforms) and the
// headlight (a white directional light along the view, when the NavigationInfo has it on), at
// most four, as shaders/styles/lights.glsl takes them.
export const MAX_LIGHTS = 4;
const NO_SPOT = -2;

/**
 * @param {object} x3dom the x3dom global (for its vector type)
 * @param {object} viewarea x3dom's view area (its lights, scene and view matrix)
 * @param {object} model the volume's model matrix (x3dom SFMatrix4f)
 * @returns {{ count: number, vectors: Float32Array, colours: Float32Array, spots: Float32Array }}
 */
export function sceneLights(x3dom, viewarea, model) {
  const toModel = model.inverse();
  const lights = [];
  const headlight = viewarea._scene?.getNavigationInfo?.()?._vf.headlight ?? true;
  if (headlight) {
    const forward = viewarea
      .getViewMatrix()
      .inverse()
      .multMatrixVec(new x3dom.fields.SFVec3f(0, 0, -1));
    lights.push({ toward: toModel.multMatrixVec(forward).negate(), colour: [1, 1, 1] });
  }
  for (const light of viewarea.getLights?.() ?? []) {
    const described = describeLight(light, toModel);
    if (described) lights.push(described);
  }
  const chosen = lights.slice(0, MAX_LIGHTS);
  const vectors = new Float32Array(4 * MAX_LIGHTS);
  const colours = new Float32Array(3 * MAX_LIGHTS);
  const spots = new Float32Array(4 * MAX_LIGHTS).fill(NO_SPOT);
  chosen.forEach((light, n) => {
    const vector = light.position ?? light.toward.normalize();
    vectors.set([vector.x, vector.y, vector.z, light.position ? 1 : 0], 4 * n);
    colours.set(light.colour, 3 * n);
    if (light.spot) spots.set(light.spot, 4 * n);
  });
  return { count: chosen.length, vectors, colours, spots };
}

/** A light of x3dom in model coordinates, or null for a kind this does not know. */
function describeLight(light, toModel) {
  const type = light.typeName?.();
  const { color, intensity } = light._vf;
  const colour = [color.r * intensity, color.g * intensity, color.b * intensity];
  const toWorld = light.getCurrentTransform();
  const transform = toModel.mult(toWorld);
  if (type === 'DirectionalLight')
    return { toward: transform.multMatrixVec(light._vf.direction).negate(), colour };
  if (type !== 'PointLight' && type !== 'SpotLight') return null;
  const position = transform.multMatrixPnt(light._vf.location);
  if (type === 'PointLight') return { position, colour };
  const direction = transform.multMatrixVec(light._vf.direction).normalize();
  return {
    position,
    colour,
    spot: [direction.x, direction.y, direction.z, Math.cos(light._vf.cutOffAngle)],
  };
}
