import { parseScene, type Scene } from "../../shared/scene.js";
import { seededRandom } from "../helpers/seededRandom.js";
import { rollingBall } from "../unit/server/cleaner/session/generatedScenes.js";

/**
 * The bench's generated rooms (issue 13): `count` furnished rooms of 6×6 to 30×30 tiles, seeded, so every
 * run of `npm run bench` judges the same rooms. Furniture is boxes on the tile grid (1 to 4 tiles a side)
 * and off it (0.3 to 3 tiles), about one box per 25 tiles; with `ball`, a ball 0.6 wide rolls to and fro
 * along a free row. The robot starts at (0,0) facing s, the end-point is the bottom-right tile; the 2×2
 * corners there stay free.
 */
export function generateBenchScene(seed: number, ball: boolean): Scene {
  const rnd = seededRandom(seed * 104_729 + (ball ? 7 : 3));
  const cols = 6 + Math.floor(rnd() * 25);
  const rows = 6 + Math.floor(rnd() * 25);
  const taken = Array.from({ length: rows }, () => Array<boolean>(cols).fill(false));
  const keep = (c: number, r: number): boolean => (c <= 1 && r <= 1) || (c >= cols - 2 && r >= rows - 2);
  const boxes = 1 + Math.floor((rnd() * cols * rows) / 25);
  const statics: Array<{ name: string; x: number; y: number; w: number; h: number }> = [];
  for (let k = 0, tries = 0; k < boxes && tries < 400; tries++) {
    const offGrid = rnd() < 0.4;
    const size = (): number =>
      offGrid ? Math.round((0.3 + rnd() * 2.7) * 100) / 100 : 1 + Math.floor(rnd() * 4);
    const w = size();
    const h = size();
    const place = (room: number, extent: number): number =>
      offGrid ? Math.round(rnd() * (room - extent) * 100) / 100 : Math.floor(rnd() * (room - extent + 1));
    const x = place(cols, w);
    const y = place(rows, h);
    if (x < 0 || y < 0) continue;
    let clear = true;
    for (let r = Math.floor(y); r < Math.ceil(y + h); r++)
      for (let c = Math.floor(x); c < Math.ceil(x + w); c++)
        if (keep(c, r) || taken[r]?.[c] !== false) clear = false;
    if (!clear) continue;
    for (let r = Math.floor(y); r < Math.ceil(y + h); r++)
      for (let c = Math.floor(x); c < Math.ceil(x + w); c++) (taken[r] as boolean[])[c] = true;
    statics.push({ name: `box-${k}`, x, y, w, h });
    k++;
  }
  const moving = ball ? rollingBall(rnd, cols, rows, taken) : [];
  return parseScene({
    name: `${ball ? "mobile" : "furnished"}-${seed}`,
    room: { cols, rows, tileSize: 0.3 },
    robot: { col: 0, row: 0, facing: "s" },
    staticObstacles: statics,
    movingObstacles: moving,
  });
}
