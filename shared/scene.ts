import { z } from "zod";
import { beamDistance } from "./sonarBeam.js";
import { describeZodError } from "./validation.js";

/**
 * The scene format (ARCHITECTURE.md §5). Tile units, x right, y down, origin top-left of the floor.
 * A scene is the simulator's ground truth; the cleaner only ever learns its `RoomInfo` (size, start, end).
 */
const facing = z.enum(["n", "e", "s", "w"], { error: "must be one of n, e, s, w" });
const num = z.number({ error: "must be a number" }).refine(Number.isFinite, "must be a finite number");
const int = z.number({ error: "must be a number" }).int("must be an integer");
const name = z
  .string({ error: "must be a string" })
  .regex(/^[A-Za-z0-9 _.-]{1,40}$/, "must be 1-40 letters, digits, spaces, '_', '.' or '-'");

const cell = z
  .object(
    { col: int.min(0, "must be >= 0"), row: int.min(0, "must be >= 0") },
    { error: "must be an object" },
  )
  .strict();

const point = z.object({ x: num, y: num });

const staticObstacle = z
  .object({
    name,
    x: num,
    y: num,
    w: num.refine((v) => v > 0, "must be > 0"),
    h: num.refine((v) => v > 0, "must be > 0"),
    activeMs: z
      .tuple([num.refine((v) => v >= 0, "must be >= 0"), num])
      .refine(([from, to]) => to > from, "the end must be after the start")
      .optional(),
  })
  .strict();

/** A moving obstacle's box; each `path` point is the box's top-left corner, like a static obstacle's x, y. */
const movingObstacle = z
  .object({
    name,
    w: num.refine((v) => v > 0, "must be > 0"),
    h: num.refine((v) => v > 0, "must be > 0"),
    speed: num.refine((v) => v > 0, "must be > 0"),
    path: z.array(point).min(2, "needs at least 2 points"),
  })
  .strict();

const sonar = z
  .object({
    name: z.enum(["sonar1", "sonar2"], { error: "must be sonar1 or sonar2" }),
    x: num,
    y: num,
    facing,
    /** the name a 2018 scene gave it (`sonar-1`): what 2018 clients hear; the cleaner's side uses `name` */
    legacyName: name.optional(),
  })
  .strict();

/** A room's id: its scene's `name` (rooms, saved maps, `MAPS_DIR/{room}.json`). */
export const ROOM_ID_RE = /^[a-z0-9-]{1,40}$/;

export const SceneSchema = z
  .object(
    {
      name: z.string().regex(ROOM_ID_RE, "must be 1-40 lowercase letters, digits or '-'"),
      room: z
        .object({
          cols: int.min(2, "must be >= 2").max(400, "must be <= 400"),
          rows: int.min(2, "must be >= 2").max(400, "must be <= 400"),
          tileSize: num.refine((v) => v > 0, "must be > 0").default(0.3),
        })
        .strict(),
      robot: z.object({ col: int.min(0, "must be >= 0"), row: int.min(0, "must be >= 0"), facing }).strict(),
      start: cell.optional(),
      end: cell.optional(),
      sonars: z.array(sonar).optional(),
      staticObstacles: z.array(staticObstacle).default([]),
      movingObstacles: z.array(movingObstacle).default([]),
    },
    { error: (iss) => (iss.input === undefined ? "is required" : "a scene must be a JSON object") },
  )
  .strict();

export type SceneInput = z.input<typeof SceneSchema>;
export type StaticObstacle = z.infer<typeof staticObstacle>;
export type MovingObstacle = z.infer<typeof movingObstacle>;
export type SonarSpec = z.infer<typeof sonar>;

/** A validated scene with every default filled in. */
export interface Scene {
  name: string;
  room: { cols: number; rows: number; tileSize: number };
  robot: { col: number; row: number; facing: "n" | "e" | "s" | "w" };
  start: { col: number; row: number };
  end: { col: number; row: number };
  sonars: SonarSpec[];
  staticObstacles: StaticObstacle[];
  movingObstacles: MovingObstacle[];
}

/** What the cleaner is told about a room: its size and the two points, never the furniture. */
export interface RoomInfo {
  name: string;
  cols: number;
  rows: number;
  start: { col: number; row: number };
  end: { col: number; row: number };
  robot: { col: number; row: number; facing: "n" | "e" | "s" | "w" };
  /**
   * What sonar1 reads with the robot on its start pose (`robot`), in tiles; null when sonar1 does not see
   * that pose. At an accepted START the cleaner takes the start pose as its own only when sonar1 reads this
   * (within half a tile): then the robot is there, whatever the last run believed. Unset: always.
   */
  startReading?: number | null;
}

export class SceneError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "SceneError";
  }
}

/** sonar1 top-left looking down, sonar2 bottom-right looking left (report §1). */
export function defaultSonars(cols: number, rows: number): SonarSpec[] {
  return [
    { name: "sonar1", x: 0.5, y: 0, facing: "s" },
    { name: "sonar2", x: cols, y: rows - 0.5, facing: "w" },
  ];
}

/**
 * Validate a parsed scene object. `label` (usually the file name) starts every message:
 * `fixed.json: staticObstacles[2].w: must be > 0`.
 */
export function parseScene(data: unknown, label = "scene"): Scene {
  const result = SceneSchema.safeParse(data);
  if (!result.success) throw new SceneError(`${label}: ${describeZodError(result.error)}`);
  const s = result.data;
  const { cols, rows } = s.room;
  const scene: Scene = {
    name: s.name,
    room: { cols, rows, tileSize: s.room.tileSize },
    robot: s.robot,
    start: s.start ?? { col: 0, row: 0 },
    end: s.end ?? { col: cols - 1, row: rows - 1 },
    sonars: s.sonars ?? defaultSonars(cols, rows),
    staticObstacles: s.staticObstacles,
    movingObstacles: s.movingObstacles,
  };
  const fail = (field: string, why: string): never => {
    throw new SceneError(`${label}: ${field}: ${why}`);
  };
  const inside = (c: { col: number; row: number }) => c.col < cols && c.row < rows;
  if (!inside(scene.robot)) fail("robot", `must be inside the ${cols}×${rows} room`);
  if (!inside(scene.start)) fail("start", `must be inside the ${cols}×${rows} room`);
  if (!inside(scene.end)) fail("end", `must be inside the ${cols}×${rows} room`);
  scene.staticObstacles.forEach((o, i) => {
    if (o.x < 0 || o.y < 0 || o.x + o.w > cols || o.y + o.h > rows)
      fail(`staticObstacles[${i}]`, `must lie inside the ${cols}×${rows} room`);
    const coversRobot =
      o.x < scene.robot.col + 1 &&
      o.x + o.w > scene.robot.col &&
      o.y < scene.robot.row + 1 &&
      o.y + o.h > scene.robot.row;
    if (coversRobot && !o.activeMs) fail(`staticObstacles[${i}]`, "must not cover the robot's starting tile");
  });
  scene.movingObstacles.forEach((o, i) =>
    o.path.forEach((p, j) => {
      if (p.x < 0 || p.y < 0 || p.x + o.w > cols || p.y + o.h > rows)
        fail(`movingObstacles[${i}].path[${j}]`, `must keep the obstacle inside the ${cols}×${rows} room`);
    }),
  );
  const r = scene.robot;
  scene.movingObstacles.forEach((o, i) => {
    const p = o.path[0] as { x: number; y: number };
    if (p.x < r.col + 1 && p.x + o.w > r.col && p.y < r.row + 1 && p.y + o.h > r.row)
      fail(`movingObstacles[${i}].path[0]`, "must not start on the robot's starting tile");
  });
  const sonarNames = new Set<string>();
  scene.sonars.forEach((so, i) => {
    if (sonarNames.has(so.name)) fail(`sonars[${i}].name`, `${so.name} is listed twice`);
    sonarNames.add(so.name);
    if (so.x < 0 || so.x > cols || so.y < 0 || so.y > rows)
      fail(`sonars[${i}]`, `must stand inside the ${cols}×${rows} room or on its edge`);
  });
  // Collisions name the object they hit, so every name must say which one it was.
  const obstacleNames = new Map<string, string>();
  const named = [
    ...scene.staticObstacles.map((o, i) => [o.name, `staticObstacles[${i}].name`] as const),
    ...scene.movingObstacles.map((o, i) => [o.name, `movingObstacles[${i}].name`] as const),
  ];
  for (const [n, field] of named) {
    if (n === "floor-border") fail(field, '"floor-border" is reserved for the walls of the room');
    const first = obstacleNames.get(n);
    if (first) fail(field, `"${n}" is already the name of ${first.replace(/\.name$/, "")}`);
    obstacleNames.set(n, field);
  }
  return scene;
}

export function roomInfo(scene: Scene): RoomInfo {
  return {
    name: scene.name,
    cols: scene.room.cols,
    rows: scene.room.rows,
    start: scene.start,
    end: scene.end,
    robot: scene.robot,
    startReading: startReadingOf(scene),
  };
}

function startReadingOf(scene: Scene): number | null {
  const sonar1 = scene.sonars.find((s) => s.name === "sonar1");
  return sonar1 ? beamDistance(sonar1, scene.robot.col + 0.5, scene.robot.row + 0.5) : null;
}
