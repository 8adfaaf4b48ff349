// WRF output (and WPS met_em input), told by its global attributes, not by its file name: what
// its variables mean beyond what the file's attributes say. T is the perturbation potential
// temperature, θ − 300 K, and stays so under its own name (its long name says it); θ is theta,
// T + 300 K, as wrf-python names it, so that no variable called T holds 317–480 K. The eta levels
// get heights from PH + PHB and every column is interpolated onto them (wrfLevels.js); MAP_PROJ
// becomes the grid's CRS with its origin at the domain's south-west corner (wrfProjection.js);
// and theta, tk (temperature) and pressure are derived where asked, as wrf-python names them.
import { InputError } from '../../support/InputError.js';
import { describeCfVariable, readCfFrame } from './cfVariable.js';
import { columnFaces, followTerrain, hasGeopotential, meanLevels } from './wrfLevels.js';
import { wrfPlace } from './wrfProjection.js';
import { printablePath } from '../../io/printable.js';

/** WRF's base-state potential temperature, which T is counted from (wrf-python's T_BASE). */
export const THETA_BASE = 300;
/** The reference pressure of potential temperature, Pa, and R/cp of dry air (287 / 1004.5). */
const REFERENCE_PRESSURE = 100000;
const KAPPA = 2 / 7;
const ETA_DIMENSIONS = /^(bottom_top|bottom_top_stag)$/;

/** Variables computed from the file's, by wrf-python's names; each input on the mass grid. */
export const DERIVED = {
  theta: {
    inputs: ['T'],
    units: 'K',
    longName: 'potential temperature (WRF T + 300 K)',
    value: (theta) => theta,
  },
  tk: {
    inputs: ['T', 'P', 'PB'],
    units: 'K',
    longName: 'temperature, θ (p / 1000 hPa)^(R/cp) with p = P + PB',
    value: (theta, p, pb) => theta * ((p + pb) / REFERENCE_PRESSURE) ** KAPPA,
  },
  pressure: {
    inputs: ['P', 'PB'],
    units: 'Pa',
    longName: 'full model pressure (P + PB)',
    value: (p, pb) => p + pb,
  },
};

/** Whether a file is WRF output or WPS input: its title says so, or it has WRF's grid attributes. */
export function isWrf(nc) {
  const attributes = nc.attributes;
  if (/\bWRF\b/i.test(String(attributes.TITLE ?? ''))) return true;
  return ['MAP_PROJ', 'DX', 'DY'].every((key) => attributes[key] !== undefined);
}

/** The derived variables a file can give (FILE:VARIABLE may name them), as variables() lists. */
export function derivedVariables(nc) {
  return Object.entries(DERIVED)
    .filter(([name, { inputs }]) => !nc.variables.has(name) && derivable(nc, inputs))
    .map(([name, { inputs, units }]) => ({
      name,
      dimensions: nc.variables.get(inputs[0]).dimensions,
      shape: nc.variables.get(inputs[0]).shape,
      units,
    }));
}

const levelsOfFiles = new WeakMap();

/**
 * The variable in each file of a series, WRF's way (see the top).
 * @returns {{ parts: object[], notes: string[] }} the descriptions (describeCfVariable's, with a
 *   `wrf` entry that readWrfFrame reads) and what the log should say, once for the series
 */
export function describeWrfVariable(files, name, options = {}) {
  const derived = files[0].variables.has(name) ? null : (ownEntry(DERIVED, name) ?? null);
  const notes = [];
  const parts = files.map((nc) => {
    if (derived && !derivable(nc, derived.inputs)) throw notDerivable(nc, name, derived);
    const inputs = (derived?.inputs ?? [name]).map((input) => {
      const description = describeCfVariable(nc, input, options);
      // T counts from 300 K: θ where it is an input of theta or tk, as the file holds it alone
      if (input === 'T' && isPerturbationTheta(nc)) {
        if (derived) potentialTemperature(description);
        else perturbationTheta(description);
      }
      return description;
    });
    const description = { ...inputs[0], wrf: { derived: null, inputs: null, terrain: false } };
    if (derived) {
      description.wrf.derived = name;
      description.wrf.inputs = inputs;
      description.units = derived.units;
      description.longName = derived.longName;
      for (const input of inputs) {
        if (JSON.stringify(input.grid) !== JSON.stringify(inputs[0].grid)) {
          throw new InputError(
            `${printablePath(nc.file)}: cannot derive ${name}: ${input.variable} is on another grid`,
          );
        }
      }
    }
    return description;
  });
  const first = parts[0];
  const source = files[0];
  if (name === 'T' && isPerturbationTheta(source)) {
    notes.push(
      `${printablePath(source.file)}: T is WRF's perturbation potential temperature (θ − ${THETA_BASE} K), ` +
        `kept as the file holds it; for θ name theta (${printablePath(source.file)}:theta, T + ${THETA_BASE} K)`,
    );
  }
  if (derived)
    notes.push(
      `${printablePath(source.file)}: ${name} derived from ${derived.inputs.join(', ')}: ${derived.longName}`,
    );
  // each file placed on its own (the series refuses files of different domains), the levels
  // the mean of them all
  const places = files.map((nc) => wrfPlace(nc, first.grid.dimensions));
  notes.push(...places[0].notes);
  const vertical = verticalOf(files, source, first, notes);
  parts.forEach((part, n) => {
    const place = places[n];
    const grid = { ...part.grid, spacing: [...part.grid.spacing], origin: [...part.grid.origin] };
    if (place.crs) {
      grid.crs = place.crs;
      [grid.origin[0], grid.origin[1]] = place.origin;
    }
    if (vertical?.centres) {
      grid.levels = vertical.centres;
      grid.spacing[2] = vertical.faces.at(-1) / vertical.centres.length;
      grid.origin[2] = 0;
      part.wrf.terrain = true;
    } else if (vertical?.eta && !grid.levels) grid.levels = vertical.eta;
    part.grid = grid;
    for (const input of part.wrf.inputs ?? []) input.grid = grid;
  });
  return { parts, notes };
}

/** Whether the file's T is WRF's θ − 300 K (it says so, or says nothing about it). */
function isPerturbationTheta(nc) {
  const t = nc.variables.get('T');
  const text = String(t?.attributes.description ?? t?.attributes.long_name ?? 'perturbation');
  return (
    t?.dimensions.some((dimension) => ETA_DIMENSIONS.test(dimension)) &&
    /perturbation|theta/i.test(text)
  );
}

function potentialTemperature(description) {
  description.packing = { ...description.packing, offset: description.packing.offset + THETA_BASE };
  description.units = 'K';
  description.longName = `potential temperature (WRF T + ${THETA_BASE} K)`;
}

function perturbationTheta(description) {
  description.units = 'K';
  description.longName = `perturbation potential temperature (θ − ${THETA_BASE} K), as WRF writes T`;
}

/** Whether a file has a derived variable's inputs, and a T that is θ − 300 K where it needs T. */
function derivable(nc, inputs) {
  if (!inputs.every((input) => nc.variables.has(input))) return false;
  return !inputs.includes('T') || isPerturbationTheta(nc);
}

function notDerivable(nc, name, { inputs }) {
  const missing = inputs.filter((input) => !nc.variables.has(input));
  const why =
    missing.length > 0
      ? `it has no ${missing.join(', ')}`
      : `its T is not WRF's perturbation potential temperature (θ − ${THETA_BASE} K on eta levels)`;
  return new InputError(
    `${printablePath(nc.file)}: cannot derive ${name} from ${inputs.join(', ')}: ${why}; name a variable the file has`,
  );
}

/** A table's own entry (a variable may be called "constructor"), else undefined. */
function ownEntry(table, key) {
  return Object.hasOwn(table, key) ? table[key] : undefined;
}

/** The levels of a variable on WRF's eta levels: heights from PH + PHB, or eta for reference. */
function verticalOf(files, source, description, notes) {
  const variable = source.variables.get(description.variable);
  const z = description.positions.z;
  const nz = description.grid.dimensions[2];
  if (z !== null && variable.dimensions[z] === 'num_metgrid_levels' && nz > 1) {
    notes.push(
      `${printablePath(source.file)}: grid: levels are WPS met_em pressure levels (num_metgrid_levels), their ` +
        'heights (GHT) not read: drawn as evenly spaced layers (set their thickness with ' +
        '--spacing DX,DY,DZ)',
    );
  }
  if (z === null || !ETA_DIMENSIONS.test(variable.dimensions[z])) return null;
  if (!hasGeopotential(source)) {
    notes.push(
      `${printablePath(source.file)}: grid: levels are eta, no PH/PHB: drawn as evenly spaced layers ` +
        '(their heights are unknown; set their thickness with --spacing DX,DY,DZ)',
    );
    const eta = source.variables.get('ZNU');
    if (!eta || eta.shape.at(-1) !== nz) return null;
    const values = Array.from(source.read('ZNU', eta.shape.length === 2 ? { 0: 0 } : {}), Number);
    return { eta: { values, units: 'eta' } };
  }
  if (!levelsOfFiles.has(files)) levelsOfFiles.set(files, meanLevels(files));
  const levels = levelsOfFiles.get(files);
  if (!levels || levels.centres.length !== nz) return null;
  const top = levels.faces.at(-1);
  const round = (value) => Math.round(value * 1000) / 1000;
  notes.push(
    `${printablePath(source.file)}: grid: WRF eta levels at their heights above the ground from PH+PHB ` +
      `(the mean over ${levels.frames} time step(s) of the domain's columns, ground from ` +
      `${levels.ground}): ${nz} layers, centres ${round(levels.centres[0])} … ` +
      `${round(levels.centres[nz - 1])} m, top face ${round(top)} m; each column interpolated ` +
      'in height onto them every frame',
  );
  return { faces: levels.faces.map(round), centres: levels.centres.map(round) };
}

/** Time step t of a described WRF variable in voxel order, NaN missing (see the top). */
export function readWrfFrame(nc, description, t) {
  const { derived, inputs, terrain } = description.wrf;
  let values;
  if (derived) {
    const [a, b, c] = inputs.map((input) => readCfFrame(nc, input, t));
    const { value } = DERIVED[derived];
    values = a;
    for (let n = 0; n < values.length; n++) values[n] = value(a[n], b?.[n], c?.[n]);
  } else values = readCfFrame(nc, description, t);
  if (terrain)
    followTerrain(values, description.grid.dimensions, columnFaces(nc, t), description.grid.levels);
  return values;
}
