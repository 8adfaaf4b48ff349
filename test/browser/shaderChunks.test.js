// One-pixel tests of the GLSL chunks (the Cesium way): each case renders one pixel of a float
// framebuffer in headless Chromium (WebGL2 on SwiftShader) and the test reads the value back.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { REPOSITORY } from '../helpers/sharedData.js';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { assembleShader } from '../../src/render/shaderSource.js';

const chunk = (name) =>
  fs.readFileSync(path.join(REPOSITORY, 'shaders/chunks', `${name}.glsl`), 'utf8');
const CHUNKS = Object.fromEntries(
  ['rayBox', 'sampleAtlas', 'composite', 'depthReconstruction', 'transferFunction'].map((name) => [
    name,
    chunk(name),
  ]),
);

/**
 * Runs `cases` (GLSL expressions giving a vec4, one per pixel) with the chunks included and an
 * optional texture (width, height, RG8 bytes) bound to `u_texture`; returns one [r, g, b, a] per case.
 */
async function runCases(page, cases, texture = null) {
  const body = cases
    .map((expression, n) => `  if (index == ${n}) result = ${expression};`)
    .join('\n');
  const fragment = assembleShader(
    `precision highp float;\nprecision highp sampler2D;\nuniform sampler2D u_texture;\nout vec4 result;\n` +
      Object.keys(CHUNKS)
        .map((name) => `#include <${name}>`)
        .join('\n') +
      `\nvoid main() {\n  int index = int(gl_FragCoord.x);\n  result = vec4(-1.0);\n${body}\n}\n`,
    CHUNKS,
  );
  const vertex = assembleShader(
    'void main() { vec2 c = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(c * 2.0 - 1.0, 0.0, 1.0); }',
    {},
  );
  return page.evaluate(
    ({ vertex, fragment, count, texture }) => {
      const canvas = document.createElement('canvas');
      const gl = canvas.getContext('webgl2');
      if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('no float framebuffers');
      const compile = (type, source) => {
        const shader = gl.createShader(type);
        gl.shaderSource(shader, source);
        gl.compileShader(shader);
        if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS))
          throw new Error(gl.getShaderInfoLog(shader));
        return shader;
      };
      const program = gl.createProgram();
      gl.attachShader(program, compile(gl.VERTEX_SHADER, vertex));
      gl.attachShader(program, compile(gl.FRAGMENT_SHADER, fragment));
      gl.linkProgram(program);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS))
        throw new Error(gl.getProgramInfoLog(program));
      const target = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, target);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, count, 1, 0, gl.RGBA, gl.FLOAT, null);
      const framebuffer = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
      if (texture) {
        const input = gl.createTexture();
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D, input);
        gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
        gl.texImage2D(
          gl.TEXTURE_2D,
          0,
          gl.RG8,
          texture.width,
          texture.height,
          0,
          gl.RG,
          gl.UNSIGNED_BYTE,
          new Uint8Array(texture.data),
        );
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      }
      gl.viewport(0, 0, count, 1);
      gl.useProgram(program);
      gl.uniform1i(gl.getUniformLocation(program, 'u_texture'), 0);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      const pixels = new Float32Array(4 * count);
      gl.readPixels(0, 0, count, 1, gl.RGBA, gl.FLOAT, pixels);
      return Array.from({ length: count }, (_, n) => Array.from(pixels.subarray(4 * n, 4 * n + 4)));
    },
    {
      vertex,
      fragment,
      count: cases.length,
      texture: texture && { ...texture, data: Array.from(texture.data) },
    },
  );
}

const close = (actual, expected, tolerance, label) => {
  expected.forEach((value, n) =>
    assert.ok(
      Math.abs(actual[n] - value) <= tolerance,
      `${label}: component ${n} is ${actual[n]}, expected ${value}`,
    ),
  );
};

test('GLSL chunks, one pixel each', { skip: browserSkip }, async (t) => {
  const browser = await launchBrowser();
  const page = await browser.newPage();
  try {
    await t.test(
      'rayBox: entry and exit distances, misses, rays along a face and from inside',
      async () => {
        const results = await runCases(page, [
          'vec4(rayBox(vec3(-5.0, 0.0, 0.0), vec3(1.0, 0.0, 0.0), vec3(-1.0), vec3(1.0)), 0.0, 0.0)',
          'vec4(rayBox(vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, -2.0), vec3(-1.0, -1.0, -0.5), vec3(1.0, 1.0, 0.5)), 0.0, 0.0)',
          'vec4(rayBox(vec3(-5.0, 3.0, 0.0), vec3(1.0, 0.0, 0.0), vec3(-1.0), vec3(1.0)), 0.0, 0.0)',
          'vec4(rayBox(vec3(-5.0, 0.5, 0.5), normalize(vec3(1.0, 1.0, 0.0)), vec3(-1.0), vec3(1.0)), 0.0, 0.0)',
        ]);
        close(results[0], [4, 6], 1e-6, 'along x');
        close(results[1], [-0.25, 0.25], 1e-6, 'from inside a flat box');
        assert.ok(results[2][1] < results[2][0], 'a miss exits before it enters');
        assert.ok(
          results[3][1] < results[3][0],
          'a diagonal ray that passes beside the box misses',
        );
      },
    );

    await t.test(
      'sampleAtlas: exact texel values, slice interpolation, clamped top and bottom, no bleeding between tiles',
      async () => {
        // a 2 × 2 tile atlas of 4 × 4 slices (3 slices): slice k holds 40 k + i + 4 j, validity 255
        const [tile, across] = [4, 2];
        const width = tile * across;
        const data = new Uint8Array(width * width * 2);
        for (let k = 0; k < 3; k++) {
          for (let j = 0; j < tile; j++) {
            for (let i = 0; i < tile; i++) {
              const p = ((Math.floor(k / across) * tile + j) * width + (k % across) * tile + i) * 2;
              data[p] = 40 * k + i + 4 * j;
              data[p + 1] = 255;
            }
          }
        }
        const call = (x, y, z) =>
          `vec4(sampleAtlas(u_texture, vec3(${x}, ${y}, ${z}), vec2(4.0), vec3(2.0, 2.0, 3.0), vec2(8.0)) * 255.0, 0.0, 0.0)`;
        const results = await runCases(
          page,
          [
            call('1.5', '2.5', '0.5'),
            call('1.5', '2.5', '1.0'),
            call('1.5', '2.5', '2.9'),
            call('1.5', '2.5', '0.1'),
            call('4.0', '2.5', '0.5'),
            call('2.0', '0.5', '0.5'),
          ],
          { width, height: width, data },
        );
        close(results[0], [1 + 8, 255], 0.02, 'texel centre of slice 0');
        close(results[1], [(9 + 49) / 2, 255], 0.05, 'half way between slices 0 and 1');
        close(results[2], [80 + 9, 255], 0.05, 'the top slice, not blended with a slice above it');
        close(results[3], [9, 255], 0.05, 'the bottom slice, not blended below');
        close(
          results[4],
          [3 + 8, 255],
          0.05,
          'the right edge stays in its tile (no bleeding into slice 1)',
        );
        close(results[5], [1.5, 255], 0.05, 'bilinear between two texels');
      },
    );

    await t.test(
      'composite: premultiplied steps, and a partial step matching its share of a whole one',
      async () => {
        const results = await runCases(page, [
          'compositeFrontToBack(vec4(0.0), vec4(0.2, 0.1, 0.0, 0.2))',
          'compositeFrontToBack(vec4(0.2, 0.0, 0.0, 0.5), vec4(0.0, 0.0, 1.0, 1.0))',
          // two half steps of a = 1 - sqrt(0.8) make one whole step of 0.2
          'compositeFrontToBack(compositeFrontToBack(vec4(0.0), partialStep(vec4(0.2, 0.1, 0.0, 0.2), 0.5)), partialStep(vec4(0.2, 0.1, 0.0, 0.2), 0.5))',
          'partialStep(vec4(0.0), 0.3)',
          'partialStep(vec4(0.5, 0.0, 0.0, 1.0), 0.25)',
        ]);
        close(results[0], [0.2, 0.1, 0, 0.2], 1e-6, 'one step');
        close(results[1], [0.2, 0, 0.5, 1], 1e-6, 'an opaque step behind a half transparent one');
        close(results[2], [0.2, 0.1, 0, 0.2], 1e-5, 'two half steps');
        close(results[3], [0, 0, 0, 0], 0, 'a transparent step stays transparent (no NaN)');
        close(results[4], [0.5, 0, 0, 1], 1e-6, 'an opaque step is opaque at any length');
      },
    );

    await t.test('depth reconstruction inverts a perspective projection', async () => {
      // gl_Position = P * (0, 0, -5, 1) for P = perspective(90°, 1, near 1, far 11); its window depth
      const [near, far, z] = [1, 11, -5];
      const a = -(far + near) / (far - near);
      const b = (-2 * far * near) / (far - near);
      const ndcZ = (a * z + b) / -z;
      const depth = (ndcZ + 1) / 2;
      const inverse = `inverse(mat4(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, ${a}, -1.0, 0.0, 0.0, ${b}, 0.0))`;
      const [result] = await runCases(page, [
        `vec4(unprojectDepth(${inverse}, vec2(0.2, -0.4), ${depth}), 0.0)`,
      ]);
      close(result, [0.2 * 5, -0.4 * 5, -5], 1e-3, 'the eye-space point');
    });
  } finally {
    await browser.close();
  }
});
