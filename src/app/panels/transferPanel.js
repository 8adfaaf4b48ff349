// The transfer-function panel: the 18-point editor with its window over the frame's histogram,
// the colour legend in the variable's units, and presets loaded and saved.
import { TransferEditor } from '../transferEditor.js';
import { drawLegend } from '../legend.js';
import { defaultPoints, parsePreset, presetJson } from '../../shared/transferPoints.js';
import { banner, status } from './banner.js';

const byId = (id) => document.getElementById(id);

// the first variable's editor and legend; a second variable's have their own (secondPanel.js)
const FIRST = { editor: 'tf', legend: 'legend', ticks: 'legend-ticks', presets: true };

/**
 * @param {object} options style (the OpacityMapVolumeStyle node), variable (its name and
 *   description), state (points, window), onChange(points, window), ids (of the editor, the
 *   legend and its ticks, and whether the preset buttons are this editor's; default the first's),
 *   defaults (the points before any are given)
 * @returns {TransferEditor}
 */
export function transferPanel({
  style,
  name,
  variable,
  state,
  onChange,
  ids = FIRST,
  defaults = defaultPoints,
}) {
  const legend = () =>
    drawLegend(
      byId(ids.legend),
      byId(ids.ticks),
      editor.table,
      editor.window,
      variable.range,
      variable.units,
    );
  const editor = new TransferEditor(byId(ids.editor), {
    points: state.points ?? defaults(),
    window: state.window,
    range: variable.range,
    units: variable.units,
    onChange: () => {
      style.setTransferFunction(editor.table);
      legend();
      onChange(editor.points, editor.window);
    },
  });
  style.setTransferFunction(editor.table);
  legend();
  if (ids.presets) wirePresets(editor, name);
  return editor;
}

function wirePresets(editor, name) {
  byId('preset-file').addEventListener('change', async (event) => {
    const file = event.target.files[0];
    if (!file) return;
    try {
      const preset = parsePreset(JSON.parse(await file.text()), file.name);
      editor.load(preset.points, preset.window);
      status(`loaded the preset ${file.name}`);
    } catch (error) {
      banner(`${file.name}: ${error.message.replace(`${file.name}: `, '')}`);
    }
    event.target.value = '';
  });
  byId('preset-save').addEventListener('click', () => {
    const blob = new Blob([JSON.stringify(presetJson(editor.points, editor.window), null, 1)], {
      type: 'application/json',
    });
    const link = document.createElement('a');
    link.href = URL.createObjectURL(blob);
    link.download = `${name}-transfer-function.json`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  });
}
