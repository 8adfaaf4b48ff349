// A small seeded generator (mulberry32): the same numbers on every machine, for the sample
// district and for random streamline seeds that a shared link must reproduce.

/** A function returning numbers in [0, 1) from a seed. */
export function seededRandom(seed) {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
