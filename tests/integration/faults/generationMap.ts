import type { SavedMap } from "../../../server/cleaner/MapStore.js";

/**
 * Maps that say which save they are: row 0 holds the generation in binary (x = 1), every other row r an
 * obstacle at column (generation + r) mod cols. A file that mixed two saves, or lost its end, does not
 * decode to one generation.
 */
export function generationMap(room: string, cols: number, rows: number, gen: number): SavedMap {
  const bits = gen.toString(2).padStart(cols, "0");
  if (bits.length > cols) throw new RangeError(`generation ${gen} does not fit in ${cols} columns`);
  const cells = [bits.replaceAll("1", "x")];
  for (let r = 1; r < rows; r++) {
    const at = (gen + r) % cols;
    cells.push(`${"0".repeat(at)}x${"0".repeat(cols - at - 1)}`);
  }
  return { room, cols, rows, cells };
}

/** The generation a map was saved as, or null when its rows do not agree on one. */
export function generationOf(map: SavedMap): number | null {
  const first = map.cells[0];
  if (first === undefined) return null;
  const gen = parseInt(first.replaceAll("x", "1"), 2);
  const expected = generationMap(map.room, map.cols, map.rows, gen).cells;
  return expected.every((row, i) => map.cells[i] === row) ? gen : null;
}
