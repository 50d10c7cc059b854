/**
 * The tests' one pseudo-random source: a linear congruential generator (Numerical Recipes' constants) that
 * gives the same sequence in [0, 1) for the same seed on every run, so a generated room, map or kill point
 * that fails can be replayed from its seed. Not for anything secret.
 */
export function seededRandom(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}
