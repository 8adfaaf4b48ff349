// The map furniture drawn on a 2D canvas: a scale bar, a north arrow and lines of text (the
// frame's time, the vertical exaggeration) in one box at the view's bottom right, away from the
// legends at its bottom left. One drawing for the overlay over the view and for the figure, at
// any pixel scale (the figure's 1, 2 or 4 × the view).

const MARGIN = 12;
const PADDING = 6;
const LINE = 15;
const ARROW_RADIUS = 19;
const FONT = 'system-ui, sans-serif';

/**
 * Draws the furniture in the bottom right corner of a `width` × `height` drawing.
 * @param {CanvasRenderingContext2D} context
 * @param {object} furniture bar ({ pixels, label } in CSS pixels, or null), north (radians
 *   clockwise from screen up), lines (texts above the bar, top first; each { text, warn }:
 *   warn draws it in amber, for what changes the picture's proportions)
 * @param {number} width the drawing's pixels
 * @param {number} height
 * @param {number} scale pixels per CSS pixel
 */
export function drawFurniture(context, { bar, north, lines }, width, height, scale) {
  context.save();
  context.scale(scale, scale);
  context.font = `12px ${FONT}`;
  const [right, bottom] = [width / scale - MARGIN, height / scale - MARGIN];
  const barWidth = bar ? Math.max(bar.pixels, context.measureText(bar.label).width) : 0;
  const textWidth = Math.max(0, ...lines.map(({ text }) => context.measureText(text).width));
  const column = Math.max(barWidth, textWidth);
  const rows = lines.length * LINE + (bar ? 22 : 0);
  const boxHeight = Math.max(rows, 2 * ARROW_RADIUS + 4) + 2 * PADDING;
  const boxWidth = column + 2 * ARROW_RADIUS + 3 * PADDING + 4;
  const [left, top] = [right - boxWidth, bottom - boxHeight];
  context.fillStyle = 'rgba(20, 22, 25, 0.7)';
  context.fillRect(left, top, boxWidth, boxHeight);
  drawArrow(context, [left + PADDING + ARROW_RADIUS + 2, top + boxHeight / 2], north);
  context.textAlign = 'right';
  context.textBaseline = 'alphabetic';
  let y = top + PADDING;
  for (const { text, warn } of lines) {
    y += LINE;
    context.fillStyle = warn ? '#ffb000' : '#e8e8e8';
    context.font = `${warn ? 'bold ' : ''}12px ${FONT}`;
    context.fillText(text, right - PADDING, y - 3);
  }
  if (bar) drawBar(context, bar, right - PADDING, bottom - PADDING);
  context.restore();
}

/** The bar, its right end at `x`, its base at `y`, its label above it. */
function drawBar(context, { pixels, label }, x, y) {
  context.strokeStyle = '#e8e8e8';
  context.lineWidth = 2;
  context.beginPath();
  context.moveTo(x - pixels, y - 6);
  context.lineTo(x - pixels, y);
  context.lineTo(x, y);
  context.lineTo(x, y - 6);
  context.stroke();
  context.fillStyle = '#e8e8e8';
  context.font = `12px ${FONT}`;
  context.textAlign = 'center';
  context.fillText(label, x - pixels / 2, y - 5);
}

/** A compass needle about `centre` in a ring, its red half toward north and an N beyond its tip. */
function drawArrow(context, [cx, cy], north) {
  context.save();
  context.translate(cx, cy);
  context.strokeStyle = 'rgba(232, 232, 232, 0.6)';
  context.lineWidth = 1;
  context.beginPath();
  context.arc(0, 0, ARROW_RADIUS, 0, 2 * Math.PI);
  context.stroke();
  // the N upright, between the needle's tip and the ring
  const letter = ARROW_RADIUS - 5;
  context.fillStyle = '#e8e8e8';
  context.font = `bold 9px ${FONT}`;
  context.textAlign = 'center';
  context.textBaseline = 'middle';
  context.fillText('N', letter * Math.sin(north), -letter * Math.cos(north));
  context.rotate(north);
  const [tip, side] = [ARROW_RADIUS - 10, 3.5];
  for (const [end, colour] of [
    [-tip, '#e23b3b'],
    [tip, '#e8e8e8'],
  ]) {
    context.fillStyle = colour;
    context.beginPath();
    context.moveTo(0, end);
    context.lineTo(side, 0);
    context.lineTo(-side, 0);
    context.fill();
  }
  context.restore();
}
