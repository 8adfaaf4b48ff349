// The shaded style's renderer half (X3D ShadedVolumeStyle): lighting on or off and the material's
// colours (X3D Material: shininess 0..1 is the exponent over 128); the scene's lights are bound by
// the renderer (src/render/sceneLights.js). Its GLSL is shaders/styles/shaded.glsl.
import { gradientProblems } from './gradientStyles.js';

export const shadedStyle = {
  kind: 'shaded',
  role: 'sample',
  chunk: 'styles/shaded',
  problems(style) {
    return [
      ...gradientProblems('ShadedVolumeStyle', style),
      ...(style.shadows
        ? ['ShadedVolumeStyle shadows are not drawn by Canyon; it is lit without them']
        : []),
    ];
  },
  prepare() {
    return {};
  },
  bind({ gl, uniform }, prepared, { lighting, material }) {
    gl.uniform1i(uniform('lighting'), lighting ? 1 : 0);
    gl.uniform1i(uniform('material'), material ? 1 : 0);
    const given = material ?? {};
    gl.uniform3fv(uniform('diffuse'), given.diffuseColor ?? [0.8, 0.8, 0.8]);
    gl.uniform3fv(uniform('specular'), given.specularColor ?? [0, 0, 0]);
    gl.uniform3fv(uniform('emissive'), given.emissiveColor ?? [0, 0, 0]);
    gl.uniform1f(uniform('ambient'), given.ambientIntensity ?? 0.2);
    gl.uniform1f(uniform('shininess'), Math.max(1, 128 * (given.shininess ?? 0.2)));
  },
};
