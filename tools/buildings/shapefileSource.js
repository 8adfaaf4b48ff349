// Building footprints with heights from a shapefile (.shp, .shx, .dbf, optional .prj and .cpg),
// streamed record by record with the `shapefile` package. Polygon, PolygonZ and PolygonM records,
// multi-part with holes; the height from a named field, a common height field, or a storeys field
// times the storey height; feet converted to metres.
import fs from 'node:fs';
import * as shapefile from 'shapefile';
import { InputError } from '../support/InputError.js';
import { crsFromPrj } from './geometry/crs.js';

export const name = 'shapefile';
export const describes = 'a shapefile (.shp)';

/** By its name: a .shp. */
export function detect(file) {
  return /\.shp$/i.test(file);
}

const HEIGHT_FIELDS = [
  'height',
  'measuredHeight',
  'AVGHT_M',
  'MEANHEIGHT',
  'HEIGHT_M',
  'HOEHE',
  'hauteur',
  'H',
  'HGT',
  'ELEVATION',
];
const STOREY_FIELDS = [
  'storeys',
  'storeysAboveGround',
  'floors',
  'num_floors',
  'numfloors',
  'levels',
  'building_l',
  'etages',
  'NUM_STOREY',
];
const ID_FIELDS = ['id', 'gml_id', 'bin', 'osm_id', 'fid', 'objectid', 'gid'];
const FEET = 0.3048;

function sibling(file, extension) {
  const base = file.replace(/\.shp$/i, '');
  for (const candidate of [`${base}.${extension}`, `${base}.${extension.toUpperCase()}`])
    if (fs.existsSync(candidate)) return candidate;
  return null;
}

/** The DBF's field names and types, from its header. */
function dbfFields(file) {
  const bytes = fs.readFileSync(file);
  if (bytes.length < 32)
    throw new InputError(`${file}: too short for a dBASE file; restore the .dbf`);
  const headerLength = bytes.readUInt16LE(8);
  const fields = [];
  for (let at = 32; at + 32 <= headerLength && bytes[at] !== 0x0d; at += 32) {
    const name = bytes.toString('latin1', at, at + 11).replace(/\0.*$/s, '');
    fields.push({ name, type: String.fromCharCode(bytes[at + 11]) });
  }
  return fields;
}

function encodingOf(file) {
  const cpg = sibling(file, 'cpg');
  if (!cpg) return 'windows-1252';
  const text = fs.readFileSync(cpg, 'latin1').trim().toLowerCase();
  if (/utf-?8/.test(text)) return 'utf-8';
  if (/8859-?1|latin-?1/.test(text)) return 'iso-8859-1';
  if (/1252/.test(text)) return 'windows-1252';
  return text || 'windows-1252';
}

const findField = (fields, names) => {
  for (const name of names) {
    const found = fields.find((field) => field.name.toLowerCase() === name.toLowerCase());
    if (found) return found;
  }
  return null;
};

/**
 * @param {string} file the .shp
 * @param {{ heightField?: string, heightUnit?: 'm'|'ft', storeyHeight?: number }} options
 */
export async function open(file, options = {}) {
  const dbf = siblingsOf(file);
  const fields = dbfFields(dbf);
  const height = heightFrom(dbf, fields, options);
  const idField = findField(fields, ID_FIELDS);
  const prj = sibling(file, 'prj');
  const crs = prj ? crsFromPrj(fs.readFileSync(prj, 'utf8')) : null;
  const encoding = encodingOf(file);
  let source;
  try {
    source = await shapefile.open(file, dbf, { encoding });
  } catch (error) {
    throw new InputError(`${file}: cannot read the shapefile (${error.message})`);
  }
  const [minX, minY, maxX, maxY] = source.bbox;
  const skipped = {};
  return {
    format: 'shapefile',
    crs,
    choice: height.choice,
    extent: [minX, minY, 0, maxX, maxY, 0],
    skipped,
    async *buildings() {
      yield* readBuildings(source, { file, dbf, height, idField, skipped });
    },
  };
}

/** The .dbf beside the .shp; refuses a shapefile without it or its .shx. */
function siblingsOf(file) {
  if (!fs.existsSync(file)) throw new InputError(`${file}: no such file; check --buildings`);
  const dbf = sibling(file, 'dbf');
  if (!dbf)
    throw new InputError(
      `${file}: no .dbf beside it; a shapefile needs its .dbf (the attributes, heights among them)`,
    );
  if (!sibling(file, 'shx')) {
    throw new InputError(
      `${file}: no .shx beside it; the shapefile is incomplete: restore the .shx (or rebuild it, e.g. ogr2ogr -f "ESRI Shapefile" out.shp in.shp)`,
    );
  }
  return dbf;
}

/**
 * Where the heights come from: the field (--height-field, a common height field, else a
 * storeys field), whether it is a height (heightField) or storeys (then storeyHeight metres
 * each), in feet, and the choice in words.
 */
function heightFrom(dbf, fields, options) {
  const fieldList = fields.map((field) => field.name).join(', ') || 'none';
  // (null where not found: findField's answer)
  let heightField;
  let storeyField = null;
  let choice;
  if (options.heightField) {
    heightField = findField(fields, [options.heightField]);
    if (!heightField)
      throw new InputError(
        `${dbf}: no field "${options.heightField}" for --height-field; fields: ${fieldList}`,
      );
    choice = `height from field "${heightField.name}" (--height-field)`;
  } else if ((heightField = findField(fields, HEIGHT_FIELDS))) {
    choice = `height from field "${heightField.name}"`;
  } else if ((storeyField = findField(fields, STOREY_FIELDS))) {
    choice = `height from field "${storeyField.name}" × ${options.storeyHeight ?? 3} m storeys`;
  } else {
    throw new InputError(
      `${dbf}: no height field found; use --height-field NAME (fields: ${fieldList})`,
    );
  }
  const field = heightField ?? storeyField;
  if (!['N', 'F', 'I', 'O', 'B', '+'].includes(field.type)) {
    throw new InputError(
      `${dbf}: field "${field.name}" holds ${field.type === 'C' ? 'text' : `type ${field.type}`}, not numbers; use --height-field NAME (fields: ${fieldList})`,
    );
  }
  const feet = options.heightUnit ? options.heightUnit === 'ft' : /(_ft|feet)$/i.test(field.name);
  if (feet && heightField) choice += ', feet converted to metres';
  return {
    field,
    isHeight: heightField !== null,
    storeyHeight: options.storeyHeight ?? 3,
    feet,
    choice,
  };
}

/** The records as buildings, counting in `skipped` those that are none (no polygon, no height). */
async function* readBuildings(source, { file, dbf, height, idField, skipped }) {
  const skip = (reason) => (skipped[reason] = (skipped[reason] ?? 0) + 1);
  const { field } = height;
  for (let record = 1; ; record++) {
    let next;
    try {
      next = await source.read();
    } catch (error) {
      throw new InputError(
        `${file}: record ${record}: cannot read (${error.message}); the file may be truncated or corrupt`,
      );
    }
    if (next.done) return;
    const { geometry, properties } = next.value;
    if (!properties)
      throw new InputError(
        `${dbf}: record ${record} has no attributes: the .dbf holds fewer records than the .shp (truncated?); restore the .dbf`,
      );
    if (!geometry) {
      skip('null shapes');
      continue;
    }
    if (geometry.type !== 'Polygon' && geometry.type !== 'MultiPolygon') {
      skip(`${geometry.type} shapes (not polygons)`);
      continue;
    }
    const metres = recordHeight(properties, height);
    if (!(metres > 0)) {
      skip(`records without a positive "${field.name}"`);
      continue;
    }
    const polygons = geometry.type === 'Polygon' ? [geometry.coordinates] : geometry.coordinates;
    yield {
      id:
        idField && properties[idField.name] !== null
          ? String(properties[idField.name])
          : String(record),
      height: metres,
      // a shapefile's footprints stand on the ground
      footprint: { polygons, base: null },
      record,
    };
  }
}

/** A record's height in metres (NaN where its field holds no number). */
function recordHeight(properties, { field, isHeight, storeyHeight, feet }) {
  const raw = Number(properties[field.name]);
  let height = isHeight ? raw : raw * storeyHeight;
  if (feet && isHeight) height *= FEET;
  return height;
}
