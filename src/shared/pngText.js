// Text chunks (tEXt) of a PNG: the converter writes each atlas's layout into its PNG as
// "canyon:atlas", so that markup naming only the image (the seed paper's Figure 2) still knows
// its slices. Reading needs no decoder: the chunks are walked as bytes.

/** The tEXt keyword → text pairs of PNG bytes (empty when there are none or it is no PNG). */
export function readPngText(bytes) {
  const data = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  const text = {};
  const signature = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
  if (!signature.every((byte, n) => data[n] === byte)) return text;
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const decoder = new TextDecoder('latin1');
  for (let at = 8; at + 8 <= data.length;) {
    const length = view.getUint32(at);
    const type = decoder.decode(data.subarray(at + 4, at + 8));
    if (type === 'IDAT' || type === 'IEND') break;
    if (type === 'tEXt') {
      const body = data.subarray(at + 8, at + 8 + length);
      const zero = body.indexOf(0);
      if (zero > 0)
        text[decoder.decode(body.subarray(0, zero))] = decoder.decode(body.subarray(zero + 1));
    }
    at += 12 + length;
  }
  return text;
}
