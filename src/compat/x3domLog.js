// x3dom writes every log line into its (hidden) log box with innerHTML, even with
// showLog="false", and those lines quote what the scene holds: a DEF name, a texture URL, a field
// value from an inlined buildings.x3d or a dataset. Markup there would run as the page's own. This
// replaces its writer by one that shows the same lines as text.

const COLOURS = { INFO: '#00ff00', WARNING: '#cd853f', ERROR: '#ff4500', EXCEPTION: '#ffff00' };

/** Makes x3dom's log write text, never markup (x3dom 1.8.3's x3dom.debug.doLog, as text). */
export function installTextLog(x3dom) {
  const debug = x3dom.debug;
  if (!debug || debug.canyonTextLog) return;
  debug.doLog = function doLog(message, type) {
    if (!debug.isActive || debug.numLinesLogged > debug.maxLinesToLog) return;
    const text =
      debug.numLinesLogged === debug.maxLinesToLog
        ? `Maximum number of log lines (=${debug.maxLinesToLog}) reached. Deactivating logging...`
        : String(message);
    if (debug.logContainer) {
      const line = document.createElement('p');
      line.style.margin = '0';
      line.style.color = COLOURS[type] ?? COLOURS.INFO;
      line.textContent = `${type}: ${text}`;
      debug.logContainer.insertBefore(line, debug.logContainer.firstChild);
    }
    debug.numLinesLogged++;
  };
  debug.canyonTextLog = true;
}
