import type { Cell } from "../../../../../shared/tiles.js";
import { seededRandom } from "../../../../helpers/seededRandom.js";

export interface GeneratedRoom {
  name: string;
  cols: number;
  rows: number;
  /** the scripted robot's ground truth: `.` free, a letter a piece of furniture (names: `names`) */
  world: string[];
  names: Record<string, string>;
  /** free tiles reachable from (0,0) */
  reachable: Cell[];
  /** a ball rolling to and fro along a row, when the room has one */
  ball: { row: number; from: number; to: number; speed: number } | null;
}

/**
 * A furnished room of 6 to 14 tiles a side: up to one box of 1 to 3 tiles a side per 20 tiles, never on the
 * start tile, its neighbours or the end tile; with `ball`, a ball 0.6 tiles wide rolls to and fro along a free
 * row, across at least 3.5 tiles (a ball rolling through the room, not one rocking on one tile).
 */
export function generateRoom(seed: number, withBall = false): GeneratedRoom {
  const rnd = seededRandom(seed * 7919 + 17);
  const cols = 6 + Math.floor(rnd() * 9);
  const rows = 6 + Math.floor(rnd() * 9);
  const grid = Array.from({ length: rows }, () => Array<string>(cols).fill("."));
  const names: Record<string, string> = {};
  const boxes = 1 + Math.floor(rnd() * ((cols * rows) / 20));
  const keep = (c: number, r: number) =>
    (c <= 1 && r <= 1) || (c === cols - 1 && r === rows - 1) || (c === cols - 2 && r === rows - 1);
  for (let k = 0, tries = 0; k < boxes && tries < 100; tries++) {
    const w = 1 + Math.floor(rnd() * 3);
    const h = 1 + Math.floor(rnd() * 3);
    const x = Math.floor(rnd() * (cols - w + 1));
    const y = Math.floor(rnd() * (rows - h + 1));
    let clear = true;
    for (let r = y; r < y + h; r++)
      for (let c = x; c < x + w; c++) if (keep(c, r) || grid[r]![c] !== ".") clear = false;
    if (!clear) continue;
    const letter = String.fromCharCode(65 + k);
    names[letter] = `box-${k}`;
    for (let r = y; r < y + h; r++) for (let c = x; c < x + w; c++) grid[r]![c] = letter;
    k++;
  }
  let ball: GeneratedRoom["ball"] = null;
  if (withBall) {
    const free = [...Array(rows).keys()].filter(
      (r) => r > 1 && r < rows - 1 && grid[r]!.every((ch) => ch === "."),
    );
    const row = free[Math.floor(rnd() * free.length)];
    const from = 0.5 + rnd();
    const to = cols - 1.6 - rnd();
    // it rolls through the room, at least 3.5 tiles: no tile is under it more than half the time
    if (row !== undefined && to - from >= 3.5) ball = { row, from, to, speed: 0.3 + rnd() * 0.3 };
  }
  const world = grid.map((r) => r.join(""));
  return { name: `room-${seed}`, cols, rows, world, names, reachable: reachableFrom(world), ball };
}

/** The free tiles connected to (0,0) through free tiles. */
export function reachableFrom(world: string[]): Cell[] {
  const free = (c: number, r: number) => world[r]?.[c] === ".";
  const seen = new Set<string>(["0,0"]);
  const out: Cell[] = [];
  const queue: Cell[] = [{ col: 0, row: 0 }];
  while (queue.length > 0) {
    const c = queue.shift()!;
    out.push(c);
    for (const [dc, dr] of [
      [1, 0],
      [-1, 0],
      [0, 1],
      [0, -1],
    ] as const) {
      const n = { col: c.col + dc, row: c.row + dr };
      const k = `${n.col},${n.row}`;
      if (free(n.col, n.row) && !seen.has(k)) {
        seen.add(k);
        queue.push(n);
      }
    }
  }
  return out;
}

/** Where the ball is: it blocks tile `cell` at `now` (ms) when its 0.6-tile box overlaps the tile. */
export function ballAt(ball: NonNullable<GeneratedRoom["ball"]>, cell: Cell, now: number): string | null {
  const span = ball.to - ball.from;
  const travelled = (ball.speed * now) / 1000;
  const lap = travelled % (2 * span);
  const x = ball.from + (lap <= span ? lap : 2 * span - lap);
  return cell.row === ball.row && x < cell.col + 1 && x + 0.6 > cell.col ? "ball" : null;
}
