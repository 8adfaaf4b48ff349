// A small reader of WebM (Matroska EBML) for tests: the video track's size and the number of
// frames (SimpleBlocks) a file holds.
const SEGMENT = 0x18538067;
const CLUSTER = 0x1f43b675;
const TRACKS = 0x1654ae6b;
const TRACK_ENTRY = 0xae;
const VIDEO = 0xe0;
const PIXEL_WIDTH = 0xb0;
const PIXEL_HEIGHT = 0xba;
const SIMPLE_BLOCK = 0xa3;
const CONTAINERS = new Set([SEGMENT, CLUSTER, TRACKS, TRACK_ENTRY, VIDEO]);

/** A variable-length integer at `at`: its value (without the marker bit for sizes) and length. */
function vint(bytes, at, keepMarker) {
  const first = bytes[at];
  let length = 1;
  while (length <= 8 && !(first & (0x80 >> (length - 1)))) length++;
  let value = keepMarker ? first : first & (0xff >> length);
  for (let n = 1; n < length; n++) value = value * 256 + bytes[at + n];
  return { value, length };
}

/** { width, height, frames, ebml } of a WebM file's bytes. */
export function readWebm(bytes) {
  const facts = {
    width: null,
    height: null,
    frames: 0,
    ebml: bytes.readUInt32BE(0) === 0x1a45dfa3,
  };
  const walk = (start, end) => {
    let at = start;
    while (at < end) {
      const id = vint(bytes, at, true);
      const size = vint(bytes, at + id.length, false);
      const body = at + id.length + size.length;
      // an unknown size (all ones) runs to the end of its parent
      const unknown = size.value === 2 ** (7 * size.length) - 1;
      const stop = unknown ? end : body + size.value;
      if (CONTAINERS.has(id.value)) walk(body, stop);
      else if (id.value === SIMPLE_BLOCK) facts.frames++;
      else if (id.value === PIXEL_WIDTH) facts.width = bytes.readUIntBE(body, size.value);
      else if (id.value === PIXEL_HEIGHT) facts.height = bytes.readUIntBE(body, size.value);
      at = stop;
    }
  };
  walk(0, bytes.length);
  return facts;
}
