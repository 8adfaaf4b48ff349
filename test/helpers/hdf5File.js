// Variables of a NetCDF-4 (HDF5) file read whole with h5wasm, as the tests compare the
// converter's output with the file itself (not through the converter's own reader).

/** `names` of `file` as plain arrays, by name. */
export async function readHdf5(file, names) {
  const { default: h5wasm } = await import('h5wasm/node');
  await h5wasm.ready;
  const h5 = new h5wasm.File(file, 'r');
  try {
    return Object.fromEntries(names.map((name) => [name, Array.from(h5.get(name).value)]));
  } finally {
    h5.close();
  }
}
