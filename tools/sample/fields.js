// Physically plausible (not simulated) fields for the sample district. Wind: a neutral log-law
// profile from the west-south-west, slowly veering, deflected along walls, slowed in the wakes of
// buildings, rising over them (w ~ u · grad h) and carrying frozen turbulence. Potential
// temperature: a hot surface layer, a weakly stable profile aloft, an urban heat island drifting
// downwind, warm air at sunlit south walls and in sheltered canyons. Missing (NaN) in buildings.
import { seededRandom } from '../../src/shared/seededRandom.js';

const KARMAN = 0.4;
const FRICTION_VELOCITY = 0.45; // m/s
const ROUGHNESS = 1.5; // m
const FROM_DEGREES = 250; // wind from the WSW

/** Static fields of the district (independent of time): smoothed masks and their gradients. */
export function prepareDistrict(mask, roof, grid) {
  const [nx, ny, nz] = grid.dimensions;
  const plane = nx * ny;
  const blurred = new Float32Array(mask.length);
  const gradientX = new Float32Array(mask.length);
  const gradientY = new Float32Array(mask.length);
  for (let k = 0; k < nz; k++) {
    const level = Float32Array.from(mask.subarray(k * plane, (k + 1) * plane));
    const smooth = blur(level, nx, ny, 2.5);
    blurred.set(smooth, k * plane);
    gradient(
      smooth,
      nx,
      ny,
      grid.spacing,
      gradientX.subarray(k * plane),
      gradientY.subarray(k * plane),
    );
  }
  const heights = blur(Float32Array.from(roof), nx, ny, 3);
  const heightX = new Float32Array(plane);
  const heightY = new Float32Array(plane);
  gradient(heights, nx, ny, grid.spacing, heightX, heightY);
  return { mask, blurred, gradientX, gradientY, heights, heightX, heightY, grid };
}

/**
 * @param {object} district from prepareDistrict
 * @param {number} seconds simulation time
 * @returns {{ temperature: Float32Array, u: Float32Array, v: Float32Array, w: Float32Array }}
 */
export function sampleFields(district, seconds) {
  const { mask, grid } = district;
  const [nx, ny, nz] = grid.dimensions;
  const [dx, dy, dz] = grid.spacing;
  const weather = weatherAt(seconds);
  const fields = {
    temperature: new Float32Array(mask.length),
    u: new Float32Array(mask.length),
    v: new Float32Array(mask.length),
    w: new Float32Array(mask.length),
  };
  const { temperature, u, v, w } = fields;
  for (let k = 0; k < nz; k++) {
    const z = (k + 0.5) * dz;
    const speed = profile(z);
    const level = { k, z, speed, advected: 0.8 * speed * seconds };
    for (let j = 0; j < ny; j++) {
      const y = (j + 0.5) * dy;
      for (let i = 0; i < nx; i++) {
        const cell = i + nx * (j + ny * k);
        if (mask[cell]) {
          temperature[cell] = u[cell] = v[cell] = w[cell] = NaN;
          continue;
        }
        sampleCell(district, weather, level, [(i + 0.5) * dx, y, i + nx * j, cell], fields);
      }
    }
  }
  return fields;
}

/**
 * What holds over the whole district at a time: the wind's direction (veering slowly), the heat
 * island's centre (drifting downwind) and the noise fields of the turbulence.
 */
function weatherAt(seconds) {
  const from = ((FROM_DEGREES + 10 * Math.sin((2 * Math.PI * seconds) / 360)) * Math.PI) / 180;
  const towardX = -Math.sin(from);
  const towardY = -Math.cos(from);
  const speed10 = profile(10);
  const drift = 0.4 * speed10 * seconds;
  return {
    seconds,
    towardX,
    towardY,
    islandX: 380 + drift * towardX,
    islandY: 430 + drift * towardY,
    noise: [0, 1, 2, 3, 4].map((n) => valueNoise(1000 + n)),
  };
}

/**
 * The wind (u, v, w) and temperature of one open cell at x, y (metres) on a level, written into
 * `fields` at `cell` (column: the cell's index in the level).
 */
function sampleCell(district, weather, level, [x, y, column, cell], fields) {
  const { blurred, gradientX, gradientY, heights, heightX, heightY } = district;
  const { towardX, towardY, noise } = weather;
  const { z, speed, advected } = level;
  // walls: remove the wind component into the nearest wall
  const near = Math.min(1, 3 * blurred[cell]);
  let normalX = gradientX[cell];
  let normalY = gradientY[cell];
  const length = Math.hypot(normalX, normalY);
  let windX = speed * towardX;
  let windY = speed * towardY;
  if (length > 1e-6) {
    normalX /= length;
    normalY /= length;
    const into = windX * normalX + windY * normalY;
    windX -= near * into * normalX;
    windY -= near * into * normalY;
  } else {
    normalY = 0;
  }
  const shelter = shelterAt(district, weather, x, y, level.k);
  const slow = 1 - 0.65 * Math.min(1, 1.5 * shelter);
  windX *= slow;
  windY *= slow;
  // flow over the (smoothed) roofs rises on the windward side, sinks in the lee
  const above = Math.max(0, z - heights[column]);
  let up = 0.25 * (windX * heightX[column] + windY * heightY[column]) * Math.exp(-above / 25);
  // frozen turbulence, carried by the mean wind
  const nxPos = (x - advected * towardX) / 20;
  const nyPos = (y - advected * towardY) / 20;
  const nzPos = z / 12;
  const gust = 0.18 * speed;
  windX += gust * noise[0](nxPos, nyPos, nzPos);
  windY += gust * noise[1](nxPos, nyPos, nzPos);
  up += 0.5 * gust * noise[2](nxPos, nyPos, nzPos);
  fields.u[cell] = windX;
  fields.v[cell] = windY;
  fields.w[cell] = up;
  // the gradient points into the building: a building to the north means its sunlit south wall
  const sunlitWall = Math.max(0, normalY) * near;
  const turbulence = 0.25 * noise[3](nxPos, nyPos, nzPos);
  fields.temperature[cell] = temperatureAt(weather, x, y, z, sunlitWall, shelter, turbulence);
}

/** Wakes: how much the buildings upwind of x, y on level k slow the flow (0 to about 1). */
function shelterAt(district, weather, x, y, k) {
  const { blurred, grid } = district;
  const [nx, ny] = grid.dimensions;
  const [dx, dy] = grid.spacing;
  const { towardX, towardY } = weather;
  let shelter = 0;
  for (let step = 1; step <= 12; step++) {
    const distance = 6 * step;
    const si = Math.round((x - distance * towardX) / dx - 0.5);
    const sj = Math.round((y - distance * towardY) / dy - 0.5);
    if (si < 0 || sj < 0 || si >= nx || sj >= ny) break;
    shelter = Math.max(shelter, blurred[si + nx * (sj + ny * k)] * Math.exp(-distance / 60));
  }
  return shelter;
}

/**
 * Potential temperature at x, y, z: the profile, the heat island, a sunlit wall, a sheltered
 * canyon, the turbulence and a slow drift of warm and cool patches.
 */
function temperatureAt(weather, x, y, z, sunlitWall, shelter, turbulence) {
  const { islandX, islandY, noise, seconds } = weather;
  const island =
    Math.exp(-((x - islandX) ** 2 + (y - islandY) ** 2) / (2 * 170 * 170)) * Math.exp(-z / 30);
  return (
    300.6 +
    0.004 * z +
    1.8 * Math.exp(-z / 6) +
    3.2 * island +
    1.1 * sunlitWall +
    0.7 * shelter * Math.exp(-z / 20) +
    turbulence +
    0.1 * noise[4](x / 8, y / 8, seconds / 60)
  );
}

/** Mean wind speed of the neutral log law at height z. */
function profile(z) {
  return (FRICTION_VELOCITY / KARMAN) * Math.log((z + ROUGHNESS) / ROUGHNESS);
}

/** Smooth 3D value noise in [-1, 1] on an integer lattice. */
function valueNoise(seed) {
  const random = seededRandom(seed);
  const size = 64;
  const table = Float32Array.from({ length: size * size * size }, () => 2 * random() - 1);
  const wrap = (n) => ((n % size) + size) % size;
  const fade = (t) => t * t * (3 - 2 * t);
  return (x, y, z) => {
    const x0 = Math.floor(x);
    const y0 = Math.floor(y);
    const z0 = Math.floor(z);
    const fx = fade(x - x0);
    const fy = fade(y - y0);
    const fz = fade(z - z0);
    let sum = 0;
    for (let c = 0; c < 8; c++) {
      const ox = c & 1;
      const oy = (c >> 1) & 1;
      const oz = c >> 2;
      const weight = (ox ? fx : 1 - fx) * (oy ? fy : 1 - fy) * (oz ? fz : 1 - fz);
      sum += weight * table[wrap(x0 + ox) + size * (wrap(y0 + oy) + size * wrap(z0 + oz))];
    }
    return sum;
  };
}

/** Separable Gaussian blur of a 2D field, edges clamped. */
function blur(field, nx, ny, sigma) {
  const radius = Math.ceil(3 * sigma);
  const kernel = Float32Array.from({ length: 2 * radius + 1 }, (_, n) =>
    Math.exp(-((n - radius) ** 2) / (2 * sigma * sigma)),
  );
  const total = kernel.reduce((a, b) => a + b, 0);
  kernel.forEach((value, n) => (kernel[n] = value / total));
  const pass = new Float32Array(field.length);
  const out = new Float32Array(field.length);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      let sum = 0;
      for (let n = -radius; n <= radius; n++)
        sum += kernel[n + radius] * field[Math.min(nx - 1, Math.max(0, i + n)) + nx * j];
      pass[i + nx * j] = sum;
    }
  }
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      let sum = 0;
      for (let n = -radius; n <= radius; n++)
        sum += kernel[n + radius] * pass[i + nx * Math.min(ny - 1, Math.max(0, j + n))];
      out[i + nx * j] = sum;
    }
  }
  return out;
}

/** Central-difference gradient per metre. */
function gradient(field, nx, ny, spacing, outX, outY) {
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const left = field[Math.max(0, i - 1) + nx * j];
      const right = field[Math.min(nx - 1, i + 1) + nx * j];
      const down = field[i + nx * Math.max(0, j - 1)];
      const up = field[i + nx * Math.min(ny - 1, j + 1)];
      outX[i + nx * j] = (right - left) / (2 * spacing[0]);
      outY[i + nx * j] = (up - down) / (2 * spacing[1]);
    }
  }
}
