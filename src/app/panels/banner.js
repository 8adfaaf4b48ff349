// The page's banner (errors and warnings over the view) and the footer's status line.
const byId = (id) => document.getElementById(id);

/**
 * A message in the page's banner (and the console); errors stay until the page reloads. A message
 * with a `key` replaces the earlier one of that key, so a growing count stays one line.
 */
export function banner(message, kind = 'error', key = null) {
  const box = byId('banner');
  let line = key ? box.querySelector(`:scope > [data-key="${key}"]`) : null;
  if (!line) {
    line = document.createElement('div');
    if (key) line.dataset.key = key;
    box.appendChild(line);
    (kind === 'error' ? console.error : console.warn)(`Canyon: ${message}`);
  }
  line.className = kind;
  line.textContent = message;
  box.hidden = false;
}

export function status(text) {
  byId('status').textContent = text;
}
