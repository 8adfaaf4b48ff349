import test from 'node:test';
import assert from 'node:assert/strict';
import { atlasLayout, atlasPixel, packAtlas, unpackAtlas } from '../../src/shared/atlasLayout.js';

test('the paper grid of 250×250×25 packs into 5×5 tiles of 1250×1250 pixels', () => {
  assert.deepEqual(atlasLayout([250, 250, 25]), {
    numberOfSlices: 25,
    slicesOverX: 5,
    slicesOverY: 5,
    tileWidth: 250,
    tileHeight: 250,
    width: 1250,
    height: 1250,
  });
});

test('layouts are as square as the slice count allows', () => {
  const layout = atlasLayout([48, 48, 14]);
  assert.equal(layout.slicesOverX * layout.slicesOverY >= 14, true);
  assert.deepEqual([layout.slicesOverX, layout.slicesOverY], [4, 4]);
  const flat = atlasLayout([101, 46, 26]);
  assert.ok(Math.max(flat.width, flat.height) <= 606, `got ${flat.width}×${flat.height}`);
});

test('an atlas larger than a GPU texture is refused with advice', () => {
  assert.throws(() => atlasLayout([5000, 5000, 25]), /crop or subsample/);
});

test('voxel (i, j, k) sits at the pixel the contract names', () => {
  const layout = atlasLayout([7, 5, 11]);
  const [nx, ny, nz] = [7, 5, 11];
  const codes = new Uint8Array(nx * ny * nz);
  for (let n = 0; n < codes.length; n++) codes[n] = 1 + (n % 250);
  const image = packAtlas(codes, layout);
  for (let k = 0; k < nz; k++) {
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const column = (k % layout.slicesOverX) * layout.tileWidth + i;
        const row = Math.floor(k / layout.slicesOverX) * layout.tileHeight + j;
        assert.deepEqual(atlasPixel(layout, i, j, k), [column, row]);
        assert.equal(image[row * layout.width + column], codes[i + nx * (j + ny * k)]);
      }
    }
  }
  // unused tiles stay missing
  const used = new Set();
  for (let k = 0; k < nz; k++) used.add(k);
  const lastTile = layout.slicesOverX * layout.slicesOverY - 1;
  if (lastTile >= nz) {
    const [column, row] = atlasPixel(layout, 0, 0, lastTile);
    assert.equal(image[row * layout.width + column], 0);
  }
});

test('pack and unpack are inverse, for grey and for RGB', () => {
  const layout = atlasLayout([9, 4, 6]);
  const count = 9 * 4 * 6;
  const grey = Uint8Array.from({ length: count }, (_, n) => (n * 7) % 256);
  assert.deepEqual(unpackAtlas(packAtlas(grey, layout), layout), grey);
  const rgb = Uint8Array.from({ length: count * 3 }, (_, n) => (n * 13) % 256);
  assert.deepEqual(unpackAtlas(packAtlas(rgb, layout, 3), layout, 3, 3), rgb);
  // reading the first channel of an RGBA image
  const rgba = packAtlas(
    Uint8Array.from({ length: count * 4 }, (_, n) => (n % 4 === 0 ? grey[n / 4] : 99)),
    layout,
    4,
  );
  assert.deepEqual(unpackAtlas(rgba, layout, 4, 1), grey);
});
