// The page's debug switches, in one place: `?canyon-NAME` in the page's address turns one on, for
// comparisons, benchmarks and tests. A link can set them, so each is bounded to what it compares
// and none can make a page allocate without its bounds.
//   canyon-whole-store   read a store frame's grid whole as one texture, not in bricks (the
//                        reference the bricks are compared with), within WHOLE_STORE_BUDGET
//   canyon-chunked-reads the tools read a store frame chunk by chunk, however small the frame
//   canyon-atlas-2d      sample the 2D atlas, not the 3D texture
//   canyon-no-skip       sample every step, empty blocks too
export const SWITCHES = [
  'canyon-whole-store',
  'canyon-chunked-reads',
  'canyon-atlas-2d',
  'canyon-no-skip',
];

// the GPU budget (bytes) of a page reading store frames whole: a quarter of it, a gigabyte, a
// frame (the finest level that fits is read)
export const WHOLE_STORE_BUDGET = 4 * 2 ** 30;

/** Whether the page's address turns the switch `name` (one of SWITCHES) on. */
export function debugSwitch(name, search = globalThis.location?.search ?? '') {
  if (!SWITCHES.includes(name)) throw new Error(`no debug switch ${name}`);
  return new RegExp(`[?&]${name}(?![\\w-])`).test(search);
}
