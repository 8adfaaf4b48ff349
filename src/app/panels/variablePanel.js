// The variable picker (#variable, in the layers' fieldset of index.html): the dataset's scalars
// with their units, the one shown selected; choosing another reopens the view on it, with its
// own range and the transfer function it was last shown with. The address: `variable`.
import { DEFAULT_WINDOW } from '../../shared/transferPoints.js';
import { nameKey } from '../addressKeys.js';

const byId = (id) => document.getElementById(id);

export const variablePanel = {
  name: 'variable',
  keys: [nameKey('variable', 'variable')],
  mount({ dataset, scalars, variable, second, reopen }) {
    const select = byId('variable');
    select.replaceChildren(
      ...scalars.map((name) => {
        const { units, longName, derivedFrom } = dataset.variables[name];
        // a scalar derived from another reads as what it is: "theta anomaly (K)", not theta_anomaly
        const shown = derivedFrom?.variable ? name.replaceAll('_', ' ') : name;
        const label = `${shown}${units ? ` (${units})` : ''}`;
        const option = new Option(label, name, false, name === variable);
        if (longName) option.title = longName;
        return option;
      }),
    );
    select.disabled = scalars.length < 2;
    // another variable has its own range: reopen on it with its default function and window
    select.addEventListener('change', () =>
      reopen({
        variable: select.value,
        points: null,
        window: DEFAULT_WINDOW,
        ...(select.value === second ? { second: null } : {}),
      }),
    );
    return null;
  },
};
