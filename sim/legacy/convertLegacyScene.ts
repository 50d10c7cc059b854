import {
  defaultSonars,
  SceneError,
  type MovingObstacle,
  type SceneInput,
  type SonarSpec,
  type StaticObstacle,
} from "../../shared/scene.js";
import type { Cell, Facing } from "../../shared/tiles.js";
import { measure } from "../SonarBank.js";
import type { LegacySceneConfig, LegacySonar } from "./LegacySceneSchema.js";
import { BlockedTiles } from "../BlockedTiles.js";
import { beamCentre, clipSpan, coversTile, round6, tileOf } from "./legacyGeometry.js";
import { convertMovingObstacle } from "./legacyMovingObstacle.js";

/**
 * How many 2018 world units one tile is, by default. A tile is the robot's size. The 2018 robot was 2-3
 * world units across (static padding 2, moving collision distance 3), and [BR]'s cell, 200 ms forward at
 * 0.2 units per frame and 60 fps, was 2.4 units. So [BR]'s 25-unit floor is 10 × 10 tiles.
 */
export const DEFAULT_TILE_WORLD_UNITS = 2.5;
/** A static obstacle of size 0 still blocked in 2018, through its padding. Here it gets this thickness. */
export const ZERO_SIZE_TILES = 0.1;

export interface LegacyConversionOptions {
  /** the scene's name (`^[a-z0-9-]{1,40}$`) */
  name: string;
  /** world units per tile; default DEFAULT_TILE_WORLD_UNITS */
  tileWorldUnits?: number;
}

export interface LegacyConversion {
  /** still to be validated with parseScene, like any scene */
  scene: SceneInput;
  /** every obstacle moved, clipped, renamed or dropped, and every sonar added, renamed or dropped */
  warnings: string[];
}

/**
 * A validated 2018 `sceneConfig.js` object as a scene (ARCHITECTURE.md §5). Pure. The rules, and why, are in
 * sim/README.md ("2018 scenes"). Throws SceneError (without a file name) when the floor cannot be a room.
 */
export function convertLegacyScene(
  config: LegacySceneConfig,
  options: LegacyConversionOptions,
): LegacyConversion {
  const unitsPerTile = options.tileWorldUnits ?? DEFAULT_TILE_WORLD_UNITS;
  if (!(unitsPerTile > 0 && Number.isFinite(unitsPerTile)))
    throw new RangeError(`tileWorldUnits must be > 0, got ${unitsPerTile}`);
  const cols = roomLength(config.floor.size.x, unitsPerTile, "x");
  const rows = roomLength(config.floor.size.y, unitsPerTile, "y");
  const scale = { cols, rows, ux: cols / config.floor.size.x, uy: rows / config.floor.size.y };
  const warnings: string[] = [];
  const names = new NameBook(warnings);
  /** which 2018 entry each obstacle came from, for the warnings: `staticObstacles[2] "box"` */
  const origin = new Map<string, string>();
  const take = (name: string, field: string): string => {
    const unique = names.take(name, field);
    origin.set(unique, field);
    return unique;
  };
  const warn = (o: { name: string }, what: string) =>
    warnings.push(`${origin.get(o.name) ?? o.name}: ${what}`);

  const start: Cell = {
    col: tileOf(config.player.position.x, cols),
    row: tileOf(config.player.position.y, rows),
  };

  // Static obstacles: centre and size, y flipped (2018 placed them at z = -y), no padding, clipped to the room.
  const statics: StaticObstacle[] = [];
  config.staticObstacles.forEach((o, i) => {
    const field = `staticObstacles[${i}] "${o.name}"`;
    const w = o.size.x * cols || ZERO_SIZE_TILES;
    const h = o.size.y * rows || ZERO_SIZE_TILES;
    if (o.size.x === 0 || o.size.y === 0)
      warnings.push(`${field}: a size of 0 is given ${ZERO_SIZE_TILES} tiles, so it still blocks as in 2018`);
    const cx = o.centerPosition.x * cols;
    const cy = (1 - o.centerPosition.y) * rows;
    const sx = clipSpan(cx - w / 2, cx + w / 2, cols);
    const sy = clipSpan(cy - h / 2, cy + h / 2, rows);
    if (!sx || !sy) return warnings.push(`${field}: lies outside the room: dropped`);
    if (cx - w / 2 < 0 || cy - h / 2 < 0 || cx + w / 2 > cols || cy + h / 2 > rows)
      warnings.push(`${field}: reaches past the floor's edge: clipped to the room`);
    statics.push({ name: take(o.name, field), x: sx.start, y: sy.start, w: sx.size, h: sy.size });
  });

  const moving: MovingObstacle[] = [];
  config.movingObstacles.forEach((o, i) => {
    const field = `movingObstacles[${i}] "${o.name}"`;
    const { result, notes } = convertMovingObstacle(o, scale);
    for (const note of notes) warnings.push(`${field}: ${note}`);
    const name = take(o.name, field);
    if (result.kind === "static") statics.push({ name, x: result.x, y: result.y, w: result.w, h: result.h });
    else moving.push({ name, w: result.w, h: result.h, speed: result.speed, path: result.path });
  });

  // The robot starts on the player's tile: nothing may stand on it there.
  const keptStatics = statics.filter((o) => {
    if (!coversTile(o, start)) return true;
    warn(o, `covers the start tile (${start.col},${start.row}): dropped`);
    return false;
  });
  const keptMoving = moving.filter((o) => {
    const [first, last] = o.path as [{ x: number; y: number }, { x: number; y: number }];
    if (!coversTile({ ...first, w: o.w, h: o.h }, start)) return true;
    if (!coversTile({ ...last, w: o.w, h: o.h }, start)) {
      o.path.reverse();
      warn(o, "starts on the start tile: it starts from the other end of its path");
      return true;
    }
    warn(o, `stays on the start tile (${start.col},${start.row}): dropped`);
    return false;
  });

  const sonars = convertSonars(config.sonars, cols, rows, start, warnings);
  const end = chooseEnd(sonars[1] as SonarSpec, cols, rows, start, keptStatics, warnings);
  const finalStatics = keptStatics.filter((o) => {
    if (!coversTile(o, end)) return true;
    warn(o, `covers the end tile (${end.col},${end.row}): dropped`);
    return false;
  });
  if (measure(sonars[0] as SonarSpec, start.col + 0.5, start.row + 0.5) === null)
    warnings.push(
      `sonar1 does not see the start tile (${start.col},${start.row}): the cleaner will refuse to start`,
    );

  return {
    scene: {
      name: options.name,
      room: { cols, rows, tileSize: 0.3 },
      robot: { ...start, facing: "n" }, // the 2018 robot starts facing north (spec §1.5)
      start,
      end,
      sonars,
      staticObstacles: finalStatics,
      movingObstacles: keptMoving,
    },
    warnings,
  };
}

function roomLength(worldUnits: number, unitsPerTile: number, axis: "x" | "y"): number {
  const tiles = Math.round(worldUnits / unitsPerTile);
  if (tiles < 2 || tiles > 400)
    throw new SceneError(
      `floor.size.${axis}: ${worldUnits} world units at ${unitsPerTile} a tile make ${tiles} ${tiles === 1 ? "tile" : "tiles"}; a room needs 2 to 400`,
    );
  return tiles;
}

/**
 * The first two 2018 sonars become sonar1 and sonar2, each looking along its axis toward the far side of the
 * room (2018 sonars saw both ways; ours see ahead). A missing sonar1 is put on the top edge above the start,
 * looking down; a missing sonar2 is the default one on the right edge of the bottom row, looking left.
 */
function convertSonars(
  list: LegacySonar[],
  cols: number,
  rows: number,
  start: Cell,
  warnings: string[],
): SonarSpec[] {
  const out: SonarSpec[] = list.slice(0, 2).map((s, i) => {
    const name = i === 0 ? "sonar1" : "sonar2";
    // 2018 clients match the upstream names: they go on hearing them (SimTcpServer's 2018 dialect)
    const legacy = s.name === name ? {} : { legacyName: s.name };
    if (s.name !== name)
      warnings.push(`sonars[${i}] "${s.name}": is called ${name} here (2018 clients still hear "${s.name}")`);
    const { x, y } = s.position;
    if (s.senseAxis.y) {
      const facing: Facing = y < 0.5 ? "s" : "n";
      return { name, x: beamCentre(x * cols, cols), y: round6(y * rows), facing, ...legacy };
    }
    const facing: Facing = x > 0.5 ? "w" : "e";
    return { name, x: round6(x * cols), y: beamCentre(y * rows, rows), facing, ...legacy };
  });
  list
    .slice(2)
    .forEach((s, i) => warnings.push(`sonars[${i + 2}] "${s.name}": only two sonars are used: dropped`));
  if (out.length === 0) {
    out.push({ name: "sonar1", x: start.col + 0.5, y: 0, facing: "s" });
    warnings.push("no sonar1: one is added on the top edge above the start tile, looking down");
  }
  if (out.length === 1) {
    out.push(defaultSonars(cols, rows)[1] as SonarSpec);
    warnings.push("no sonar2: one is added on the right edge of the bottom row, looking left");
  }
  return out;
}

/**
 * The end is where sonar2 sees the robot: the tile of its beam nearest the sonar (so nearest the room's
 * corner, for a sonar there) that no static obstacle touches and that the start can reach; failing that, the
 * nearest free one; failing that, the nearest one (and what covers it is dropped by the caller).
 */
function chooseEnd(
  sonar2: SonarSpec,
  cols: number,
  rows: number,
  start: Cell,
  statics: StaticObstacle[],
  warnings: string[],
): Cell {
  const beam: Array<Cell & { d: number }> = [];
  for (let row = 0; row < rows; row++)
    for (let col = 0; col < cols; col++) {
      const d = measure(sonar2, col + 0.5, row + 0.5);
      if (d !== null && !(col === start.col && row === start.row)) beam.push({ col, row, d });
    }
  beam.sort((a, b) => a.d - b.d);
  const grid = new BlockedTiles(cols, rows, statics);
  const reachable = grid.reachableFrom(start);
  const free = beam.filter((c) => !grid.has(c));
  const best = free.find((c) => reachable.has(`${c.col},${c.row}`));
  const cell = best ?? free[0] ?? beam[0] ?? { col: cols - 1, row: rows - 1 };
  if (!best && free[0])
    warnings.push(`end (${cell.col},${cell.row}): no tile sonar2 sees can be reached from the start`);
  return { col: cell.col, row: cell.row };
}

/** Obstacle names must be unique and not "floor-border" in a scene; 2018 did not care. Clashes get a suffix. */
class NameBook {
  private readonly used = new Set<string>(["floor-border"]);

  constructor(private readonly warnings: string[]) {}

  take(name: string, field: string): string {
    let unique = name;
    for (let n = 2; this.used.has(unique); n++) unique = `${name.slice(0, 36)}-${n}`;
    if (unique !== name) this.warnings.push(`${field}: the name "${name}" is taken: renamed "${unique}"`);
    this.used.add(unique);
    return unique;
  }
}
