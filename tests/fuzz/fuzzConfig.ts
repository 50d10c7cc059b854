/**
 * How hard the fuzz suites push. CI (`vitest run`) uses a fixed seed and few runs, so a failure is
 * reproducible and the whole set stays well under a minute; `npm run fuzz` sets FUZZ_RUNS (many more runs)
 * and, unless FUZZ_SEED is given, a random seed that is printed, so a failure found there can be replayed
 * with `FUZZ_SEED=<seed> npm run fuzz`. fast-check prints the seed and the shrunk counterexample too.
 */
const DEFAULT_SEED = 20_180_707;

function positiveInt(name: string, raw: string | undefined): number | undefined {
  if (raw === undefined || raw === "") return undefined;
  const n = Number(raw);
  if (!Number.isSafeInteger(n) || n < 0) throw new Error(`${name} must be a whole number >= 0, got "${raw}"`);
  return n;
}

const runsOverride = positiveInt("FUZZ_RUNS", process.env.FUZZ_RUNS);
const seedOverride = positiveInt("FUZZ_SEED", process.env.FUZZ_SEED);
/** `npm run fuzz` sets FUZZ_RUNS; then the seed is random unless FUZZ_SEED says otherwise. */
const long = runsOverride !== undefined;
export const FUZZ_SEED = seedOverride ?? (long ? Math.floor(Math.random() * 2 ** 31) : DEFAULT_SEED);

if (long || seedOverride !== undefined)
  process.stderr.write(`fuzz: seed ${FUZZ_SEED}, ${runsOverride ?? "default"} runs per property\n`);

/** The fast-check parameters of one property: `ciRuns` runs in CI, FUZZ_RUNS under `npm run fuzz`. */
export function fuzzParams(ciRuns: number): { seed: number; numRuns: number } {
  return { seed: FUZZ_SEED, numRuns: runsOverride ?? ciRuns };
}

/** A test timeout that grows with the number of runs: `msPerRun` for each, plus a base. */
export function fuzzTimeout(ciRuns: number, msPerRun: number, baseMs = 30_000): number {
  return baseMs + fuzzParams(ciRuns).numRuns * msPerRun;
}
