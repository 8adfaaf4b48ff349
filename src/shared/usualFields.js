// The fields a meteorologist opens a run for, in the order they look at them: potential
// temperature, temperature, the wind (u, v, w and its speed), humidity, turbulent kinetic energy
// and pressure, as PALM, WRF, uDALES/DALES, ENVI-met, EULAG and CF files name them. The converter's
// --inspect suggests these and nothing else, and the viewer opens a dataset on the best of them,
// so a run of 100 WRF variables does not open on its cloud fraction. Pure: no Node or DOM, it
// runs in the browser too.

/** What a name, long name or units must be to count as a field; `avoid` says what must not. */
const FIELDS = [
  {
    field: 'potential temperature',
    names: /^(theta|thetal?|pt|th|thl|potential_temperature)$/i,
    text: /potential (air )?temperature|^air_potential_temperature$/i,
  },
  {
    field: 'temperature',
    names: /^(t|ta|tk|tt|temp|temperature|air_temperature|tair)$/i,
    text: /^(air )?temperature\b|^air_temperature$/i,
  },
  {
    field: 'eastward wind',
    names: /^(u|ua|uu|u_?wind)$|^u[-_ ]component[-_ ]of[-_ ]wind/i,
    text: /^(flow u|x-wind component|eastward[ _]wind|u[-_ ]component of wind)\b/i,
  },
  {
    field: 'northward wind',
    names: /^(v|va|vv|v_?wind)$|^v[-_ ]component[-_ ]of[-_ ]wind/i,
    text: /^(flow v|y-wind component|northward[ _]wind|v[-_ ]component of wind)\b/i,
  },
  {
    field: 'upward wind',
    names: /^(w|wa|ww|w_?wind)$/i,
    text: /^(flow w|z-wind component|upward[ _]air[ _]velocity|vertical (wind|velocity))\b/i,
  },
  {
    field: 'wind speed',
    names: /^(wind_?speed|speed|wspd)$/i,
    text: /^wind speed\b/i,
  },
  {
    field: 'humidity',
    names: /^(q|qv|qvapor|qt|rh|specific_humidity|relative_humidity)$/i,
    text: /^(spec(ific|\.)?|relative) humidity\b|^water vapou?r mixing ratio\b/i,
  },
  {
    field: 'turbulent kinetic energy',
    names: /^(e|tke)$/i,
    // PALM's e; WRF's E is the Coriolis term (s-1): a bare e counts by its units or in PALM
    ambiguous: /^e$/i,
    units: /^m2 ?\/? ?s-?2$|^m²\/s²$/i,
    text: /turbulent kinetic energy|^tke$/i,
  },
  {
    field: 'pressure',
    names: /^(p|pressure|pres|air_pressure)$/i,
    text: /^(full model |air )?pressure\b/i,
  },
];

/** Never usual, and last whenever something better exists: categories, masks, coordinates. */
const AVOID =
  /cloud ?fra|cldfra|cloud cover|mask|\bflag\b|categor|classification|_type$|\btype\b|lu_index|^(isltyp|ivgtyp|objects)\b|mapfac|map (scale )?factor|^xlat|^xlong|^(lat|lon|latitude|longitude)$|latitude|longitude|coriolis|^(cosalpha|sinalpha)$|building_id|\bid\b/i;

/** What makes a field not that field: a perturbation, a surface or 2-m value, a change. */
const NOT_THE_FIELD =
  /perturbation|base[- ]state|\bdelta\b|change|\b(2|10) ?m\b|^surface|\bsfc\b|skin|soil|sea level|\bmsl\b|dew ?point|virtual|normalised/i;

/** WRF's perturbations and base states, which its own T, P and PH are (theta, tk, pressure are the fields). */
const MODEL_EXCLUDED = { wrf: /^(T|P|PB|PH|PHB|MU|MUB)$/ };

/**
 * The usual field a variable is, from its name, long name and units.
 * @param {string} name the variable's name
 * @param {{ longName?: string|null, units?: string|null, model?: string|null }} [hint]
 *   model: 'wrf', 'palm', … when known (WRF's T is a perturbation, not a temperature)
 * @returns {string|null} 'potential temperature', 'temperature', 'eastward wind', 'northward
 *   wind', 'upward wind', 'wind speed', 'humidity', 'turbulent kinetic energy', 'pressure', or null
 */
export function usualField(name, hint = {}) {
  const longName = String(hint.longName ?? '');
  const units = String(hint.units ?? '').trim();
  if (isAvoided(name, longName)) return null;
  if (Object.hasOwn(MODEL_EXCLUDED, hint.model ?? '') && MODEL_EXCLUDED[hint.model].test(name))
    return null;
  if (NOT_THE_FIELD.test(longName) || NOT_THE_FIELD.test(name)) return null;
  for (const { field, names, text, ambiguous, units: needed } of FIELDS) {
    if (!names.test(name) && !text.test(name) && !text.test(longName)) continue;
    if (ambiguous?.test(name) && !needed.test(units) && hint.model !== 'palm') continue;
    return field;
  }
  return null;
}

/** Whether a variable is a category, mask or coordinate (never a default when anything else is). */
export function isAvoided(name, longName = '') {
  return AVOID.test(name) || AVOID.test(String(longName ?? ''));
}

/**
 * Names best first: the usual fields in the order of FIELDS (see the top), then the others as
 * given, then categories, masks and coordinates.
 * @param {string[]} names
 * @param {{ longNames?: Record<string, string>, units?: Record<string, string>, model?: string|null }} [hints]
 * @returns {string[]} the same names, reordered
 */
export function rankVariables(names, hints = {}) {
  const order = FIELDS.map(({ field }) => field);
  const rank = (name) => {
    const hint = hintFor(name, hints);
    const field = usualField(name, hint);
    if (field) return order.indexOf(field);
    return isAvoided(name, hint.longName) ? order.length + 1 : order.length;
  };
  return names
    .map((name, index) => ({ name, index, rank: rank(name) }))
    .sort((a, b) => a.rank - b.rank || a.index - b.index)
    .map(({ name }) => name);
}

/** The usual fields among names, best first (rankVariables less the rest). */
export function usualVariables(names, hints = {}) {
  return rankVariables(names, hints).filter((name) => usualField(name, hintFor(name, hints)));
}

/**
 * The scalar variable of a dataset.json the viewer opens first: θ or temperature, else the next
 * usual field, never a category or mask when anything else exists; else the first scalar.
 * @param {{ variables?: Record<string, { kind: string, units?: string, longName?: string }> }} dataset
 * @returns {string|null} its name, null when the dataset has no scalar
 */
export function defaultVariable(dataset) {
  const variables = dataset?.variables ?? {};
  const scalars = Object.keys(variables).filter((name) => variables[name]?.kind === 'scalar');
  const longNames = {};
  const units = {};
  for (const name of scalars) {
    longNames[name] = variables[name].longName ?? null;
    units[name] = variables[name].units ?? null;
  }
  return rankVariables(scalars, { longNames, units })[0] ?? null;
}

function hintFor(name, { longNames, units, model } = {}) {
  // own keys only: a variable may be called "constructor"
  const own = (table) => (table && Object.hasOwn(table, name) ? table[name] : null);
  return { longName: own(longNames), units: own(units), model: model ?? null };
}
