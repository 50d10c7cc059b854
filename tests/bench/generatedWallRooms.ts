import { parseScene, type Scene } from "../../shared/scene.js";
import { FACING_DELTA } from "../../shared/tiles.js";
import { seededRandom } from "../helpers/seededRandom.js";

/** A wall before it is placed: its tile box (one tile thick) and how it fills that box. */
interface Wall {
  name: string;
  horizontal: boolean;
  /** the first tile along its length and across it, and how many tiles long */
  along: number;
  across: number;
  length: number;
  /** off the grid: a strip `thick` tiles deep, `offset` into its tile row (or column); on it: the whole tile */
  thick: number;
  offset: number;
}

/**
 * Generated rooms with long thin objects (issue 13: rooms like the 2018 scene br-2018, whose four walls the
 * furnished generator's small boxes never resemble): `seed` gives a room of 8×8 to 30×30 tiles with walls one
 * tile thick and 3 tiles long up to the room's side less 2, about one per 50 tiles, a third of them joined
 * to a second, perpendicular wall at one end (an L, each arm named on its own: names are unique), some along
 * the room's edge. Half lie on the tile grid (the whole tile row), half are strips 0.1 to 0.5 tiles deep
 * somewhere inside their tile row, as br-2018's are. The robot starts at (0,0) facing s, the end-point is the
 * bottom-right tile; the 2×2 corners there stay free, and walls never touch each other but at an L's corner.
 */
export function generateWallScene(seed: number): Scene {
  const rnd = seededRandom(seed * 7_919 + 11);
  const cols = 8 + Math.floor(rnd() * 23);
  const rows = 8 + Math.floor(rnd() * 23);
  const taken = Array.from({ length: rows }, () => Array<boolean>(cols).fill(false));
  const keep = (c: number, r: number): boolean => (c <= 1 && r <= 1) || (c >= cols - 2 && r >= rows - 2);
  const tilesOf = (w: Wall): Array<[number, number]> =>
    Array.from({ length: w.length }, (_, k) =>
      w.horizontal ? [w.along + k, w.across] : [w.across, w.along + k],
    );
  // a wall may not overlap another's tiles, nor touch them side by side (a wall two tiles thick is a box)
  const fits = (w: Wall, joint: [number, number] | null): boolean =>
    tilesOf(w).every(([c, r]) => {
      if (c < 0 || r < 0 || c >= cols || r >= rows || keep(c, r) || taken[r]?.[c] !== false) return false;
      for (const { dc, dr } of Object.values(FACING_DELTA)) {
        const [nc, nr] = [c + dc, r + dr];
        if (joint && nc === joint[0] && nr === joint[1]) continue;
        if (taken[nr]?.[nc] === true) return false;
      }
      return true;
    });
  const walls: Wall[] = [];
  const place = (w: Wall): void => {
    for (const [c, r] of tilesOf(w)) (taken[r] as boolean[])[c] = true;
    walls.push(w);
  };
  const strip = (): { thick: number; offset: number } => {
    if (rnd() < 0.5) return { thick: 1, offset: 0 };
    const thick = Math.round((0.1 + rnd() * 0.4) * 100) / 100;
    return { thick, offset: Math.round(rnd() * (1 - thick) * 100) / 100 };
  };
  const count = 1 + Math.floor((cols * rows) / 50);
  for (let k = 0, tries = 0; walls.length < count && tries < 400; tries++) {
    const horizontal = rnd() < 0.5;
    const side = horizontal ? cols : rows;
    const other = horizontal ? rows : cols;
    const length = 3 + Math.floor(rnd() * Math.max(1, side - 4));
    const along = Math.floor(rnd() * (side - length + 1));
    // one wall in four along the room's edge (br-2018's four), the others anywhere
    const edge = rnd() < 0.25;
    const across = edge ? (rnd() < 0.5 ? 0 : other - 1) : Math.floor(rnd() * other);
    const wall: Wall = { name: `wall-${k}`, horizontal, along, across, length, ...strip() };
    if (!fits(wall, null)) continue;
    place(wall);
    k++;
    if (rnd() >= 1 / 3) continue;
    // an L: a perpendicular arm from one end of the wall, on either side of it
    const atStart = rnd() < 0.5;
    const end = atStart ? along : along + length - 1;
    const armLength = 3 + Math.floor(rnd() * Math.max(1, other - 4));
    const down = rnd() < 0.5;
    const arm: Wall = {
      name: `wall-${k}`,
      horizontal: !horizontal,
      along: down ? across + 1 : across - armLength,
      across: end,
      length: armLength,
      ...strip(),
    };
    const joint: [number, number] = horizontal ? [end, across] : [across, end];
    if (!fits(arm, joint)) continue;
    place(arm);
    k++;
  }
  const statics = walls.map((w) => {
    const from = w.across + w.offset;
    return w.horizontal
      ? { name: w.name, x: w.along, y: from, w: w.length, h: w.thick }
      : { name: w.name, x: from, y: w.along, w: w.thick, h: w.length };
  });
  return parseScene({
    name: `walls-${seed}`,
    room: { cols, rows, tileSize: 0.3 },
    robot: { col: 0, row: 0, facing: "s" },
    staticObstacles: statics,
  });
}
