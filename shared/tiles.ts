/**
 * Tile states of the cleaner's map (report §2.2.1):
 * 0 not yet cleaned, 1 cleaned, x obstacle, t obstacle just met (maybe mobile), p possible obstacle to re-check.
 */
export const TILE_STATES = ["0", "1", "x", "t", "p"] as const;
export type TileState = (typeof TILE_STATES)[number];

export type Facing = "n" | "e" | "s" | "w";
export const FACINGS: readonly Facing[] = ["n", "e", "s", "w"];

export interface Cell {
  col: number;
  row: number;
}

export interface Pose extends Cell {
  facing: Facing;
}

/** Unit step of a heading, in tile coordinates (x right, y down). */
export const FACING_DELTA: Record<Facing, { dc: number; dr: number }> = {
  n: { dc: 0, dr: -1 },
  e: { dc: 1, dr: 0 },
  s: { dc: 0, dr: 1 },
  w: { dc: -1, dr: 0 },
};

export function turnLeft(f: Facing): Facing {
  return FACINGS[(FACINGS.indexOf(f) + 3) % 4] as Facing;
}

export function turnRight(f: Facing): Facing {
  return FACINGS[(FACINGS.indexOf(f) + 1) % 4] as Facing;
}

/** The opposite heading: the way the robot goes when it moves backward. */
export function reverse(f: Facing): Facing {
  return FACINGS[(FACINGS.indexOf(f) + 2) % 4] as Facing;
}
