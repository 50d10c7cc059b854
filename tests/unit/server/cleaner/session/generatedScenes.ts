import { parseScene, type Scene } from "../../../../../shared/scene.js";
import { seededRandom } from "../../../../helpers/seededRandom.js";

export type SceneKind = "grid" | "off-grid" | "tiny" | "ball";

/**
 * A furnished scene for the real simulator (fractional furniture, which the scripted robot cannot model),
 * 6 to 14 tiles a side, robot at (0,0) facing s, end-point at the bottom right; nothing touches the 2×2
 * corners there:
 * - "grid": boxes of 1 to 3 tiles a side on the tile grid;
 * - "off-grid": boxes of 0.2 to 2.7 tiles a side anywhere;
 * - "tiny": one box of 0.1 to 0.6 tiles a side (it blocks one tile, maybe two);
 * - "ball": grid and off-grid boxes, and a ball 0.6 wide rolling to and fro along a free row across at
 *   least 3.5 tiles.
 */
export function generateScene(seed: number, kind: SceneKind): Scene {
  const rnd = seededRandom(seed * 7919 + 17 + kind.length * 1_000_003);
  const cols = 6 + Math.floor(rnd() * 9);
  const rows = 6 + Math.floor(rnd() * 9);
  const taken = Array.from({ length: rows }, () => Array<boolean>(cols).fill(false));
  const keep = (c: number, r: number) => (c <= 1 && r <= 1) || (c >= cols - 2 && r >= rows - 2);
  const boxes = kind === "tiny" ? 1 : 1 + Math.floor(rnd() * ((cols * rows) / 20));
  const statics: Array<{ name: string; x: number; y: number; w: number; h: number }> = [];
  for (let k = 0, tries = 0; k < boxes && tries < 200; tries++) {
    const offGrid = kind === "off-grid" || (kind === "ball" && rnd() < 0.4);
    const size = (min: number, span: number) => Math.round((min + rnd() * span) * 100) / 100;
    const w = kind === "tiny" ? size(0.1, 0.5) : offGrid ? size(0.2, 2.5) : 1 + Math.floor(rnd() * 3);
    const h = kind === "tiny" ? size(0.1, 0.5) : offGrid ? size(0.2, 2.5) : 1 + Math.floor(rnd() * 3);
    const place = (room: number, extent: number) =>
      kind === "tiny" || offGrid
        ? Math.round(rnd() * (room - extent) * 100) / 100
        : Math.floor(rnd() * (room - extent + 1));
    const x = place(cols, w);
    const y = place(rows, h);
    let clear = true;
    for (let r = Math.floor(y); r < Math.ceil(y + h); r++)
      for (let c = Math.floor(x); c < Math.ceil(x + w); c++) if (keep(c, r) || taken[r]![c]) clear = false;
    if (!clear) continue;
    for (let r = Math.floor(y); r < Math.ceil(y + h); r++)
      for (let c = Math.floor(x); c < Math.ceil(x + w); c++) taken[r]![c] = true;
    statics.push({ name: `box-${k}`, x, y, w, h });
    k++;
  }
  const moving = kind === "ball" ? rollingBall(rnd, cols, rows, taken) : [];
  return parseScene({
    name: `${kind}-${seed}`,
    room: { cols, rows, tileSize: 0.3 },
    robot: { col: 0, row: 0, facing: "s" },
    staticObstacles: statics,
    movingObstacles: moving,
  });
}

export interface RollingBall {
  name: string;
  w: number;
  h: number;
  speed: number;
  path: Array<{ x: number; y: number }>;
}

/**
 * A ball 0.6 wide rolling to and fro across at least 3.5 tiles of a row that no furniture (`taken`)
 * touches, away from the borders; none when no such row is left.
 */
export function rollingBall(
  rnd: () => number,
  cols: number,
  rows: number,
  taken: boolean[][],
): RollingBall[] {
  const free = [...Array(rows).keys()].filter((r) => r > 1 && r < rows - 1 && taken[r]!.every((t) => !t));
  const row = free[Math.floor(rnd() * free.length)];
  const from = Math.round((0.5 + rnd()) * 100) / 100;
  const to = Math.round((cols - 1.6 - rnd()) * 100) / 100;
  const speed = Math.round((0.2 + rnd() * 0.4) * 100) / 100;
  if (row === undefined || to - from < 3.5) return [];
  const path = [
    { x: from, y: row + 0.2 },
    { x: to, y: row + 0.2 },
  ];
  return [{ name: "ball", w: 0.6, h: 0.6, speed, path }];
}
