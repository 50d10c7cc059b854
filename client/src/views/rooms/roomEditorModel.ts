import { defaultSonars, SceneError, type Scene, type SonarSpec } from "../../../../shared/scene.js";
import type { Facing } from "../../../../shared/tiles.js";
import { parseRoom } from "../../../../sim/parseRoom.js";

/** What can be selected in the editor (and what a command acts on). */
export type ItemRef =
  | { kind: "static"; index: number }
  | { kind: "moving"; index: number }
  | { kind: "waypoint"; index: number; point: number }
  | { kind: "robot" }
  | { kind: "end" }
  | { kind: "sonar"; name: "sonar1" | "sonar2" };

/**
 * One edit. `gesture` ties the commands of one drag (or one held key) together: they make one undo step.
 * `free` is placement without snapping (Alt held): positions to 0.01 tile instead of whole tiles.
 */
export type EditCommand = { gesture?: number } & (
  | { type: "load"; scene: Scene }
  | { type: "select"; ref: ItemRef | null }
  | { type: "renameRoom"; name: string }
  | { type: "resizeRoom"; cols: number; rows: number }
  | { type: "addFurniture" }
  | { type: "addMoving" }
  | { type: "moveTo"; ref: ItemRef; x: number; y: number; free: boolean }
  | { type: "moveBy"; ref: ItemRef; dx: number; dy: number }
  | { type: "resizeTo"; ref: ItemRef; w: number; h: number; free: boolean }
  | { type: "resizeBy"; ref: ItemRef; dw: number; dh: number }
  | { type: "setName"; ref: ItemRef; name: string }
  | { type: "setFacing"; ref: ItemRef; facing: Facing }
  | { type: "setActive"; index: number; activeMs: [number, number] | null }
  | { type: "setSpeed"; index: number; speed: number }
  | { type: "addWaypoint"; index: number }
  | { type: "remove"; ref: ItemRef }
);

export interface EditorState {
  /** the room being edited: a draft, valid or not */
  readonly scene: Scene;
  readonly selected: ItemRef | null;
  readonly past: readonly Scene[];
  readonly future: readonly Scene[];
  /** the gesture of the last edit; a later edit of the same gesture joins its undo step */
  readonly gesture: number | null;
  /** what is wrong with the draft, in the server's words (sim/parseRoom.ts), or null when it can be saved */
  readonly problem: string | null;
}

const UNDO_DEPTH = 200;
/** the smallest furniture side, in tiles */
const MIN_SIDE = 0.1;

const round = (v: number) => Math.round(v * 100) / 100;
const clamp = (v: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, v));
const place = (v: number, free: boolean) => (free ? round(v) : Math.round(v));

/** What is wrong with a scene, in the words the server answers a save with (without the "scene: " label). */
export function roomProblem(scene: Scene): string | null {
  try {
    parseRoom(scene, "scene");
    return null;
  } catch (err) {
    if (err instanceof SceneError) return err.message.replace(/^scene: /, "");
    throw err;
  }
}

/** The item a problem is about (`staticObstacles[2].w: …` → furniture 2), to highlight it. */
export function problemItem(problem: string | null): ItemRef | null {
  const m = /^(staticObstacles|movingObstacles|sonars)\[(\d+)\]|^(robot|start|end)\b/.exec(problem ?? "");
  if (!m) return null;
  if (m[3] === "end") return { kind: "end" };
  if (m[3]) return { kind: "robot" };
  const index = Number(m[2]);
  if (m[1] === "staticObstacles") return { kind: "static", index };
  if (m[1] === "movingObstacles") return { kind: "moving", index };
  return { kind: "sonar", name: index === 0 ? "sonar1" : "sonar2" };
}

export function sameItem(a: ItemRef | null, b: ItemRef | null): boolean {
  return JSON.stringify(a) === JSON.stringify(b);
}

/** A fresh editor over `scene` (no undo history). */
export function openEditor(scene: Scene): EditorState {
  return { scene, selected: null, past: [], future: [], gesture: null, problem: roomProblem(scene) };
}

/** A new room: `cols` × `rows`, empty, the robot top-left facing south, the end bottom-right. */
export function blankRoom(name: string, cols = 6, rows = 6): Scene {
  return {
    name,
    room: { cols, rows, tileSize: 0.3 },
    robot: { col: 0, row: 0, facing: "s" },
    start: { col: 0, row: 0 },
    end: { col: cols - 1, row: rows - 1 },
    sonars: defaultSonars(cols, rows),
    staticObstacles: [],
    movingObstacles: [],
  };
}

/**
 * Apply one edit. Pure: the state is never changed in place. An edit that changes nothing (a move onto
 * the same place, a selection) leaves the undo stacks alone.
 */
export function edit(state: EditorState, cmd: EditCommand): EditorState {
  if (cmd.type === "load") return openEditor(cmd.scene);
  // a selection is no edit: it leaves the gesture alone (a drag refocuses its item while it moves)
  if (cmd.type === "select")
    return sameItem(cmd.ref, state.selected) ? state : { ...state, selected: cmd.ref };
  const { scene, selected } = change(state.scene, state.selected, cmd);
  if (scene === state.scene) return { ...state, selected };
  const joins = cmd.gesture !== undefined && cmd.gesture === state.gesture;
  const past = joins ? state.past : [...state.past, state.scene].slice(-UNDO_DEPTH);
  return { scene, selected, past, future: [], gesture: cmd.gesture ?? null, problem: roomProblem(scene) };
}

export function undo(state: EditorState): EditorState {
  const previous = state.past.at(-1);
  if (!previous) return state;
  return {
    scene: previous,
    selected: stillThere(previous, state.selected),
    past: state.past.slice(0, -1),
    future: [state.scene, ...state.future],
    gesture: null,
    problem: roomProblem(previous),
  };
}

export function redo(state: EditorState): EditorState {
  const next = state.future[0];
  if (!next) return state;
  return {
    scene: next,
    selected: stillThere(next, state.selected),
    past: [...state.past, state.scene],
    future: state.future.slice(1),
    gesture: null,
    problem: roomProblem(next),
  };
}

function stillThere(scene: Scene, ref: ItemRef | null): ItemRef | null {
  if (ref?.kind === "static") return ref.index < scene.staticObstacles.length ? ref : null;
  if (ref?.kind === "moving") return ref.index < scene.movingObstacles.length ? ref : null;
  if (ref?.kind === "waypoint")
    return (scene.movingObstacles[ref.index]?.path.length ?? 0) > ref.point ? ref : null;
  return ref;
}

/** A name no obstacle has: `furniture 1`, `furniture 2`, … */
function freeName(scene: Scene, base: string): string {
  const taken = new Set([...scene.staticObstacles, ...scene.movingObstacles].map((o) => o.name));
  for (let i = 1; ; i++) if (!taken.has(`${base} ${i}`)) return `${base} ${i}`;
}

/**
 * A sonar on the wall nearest `cell`, looking at it (ties: top, right, bottom, left, so a new room's sonars
 * are the default ones): sonar1 follows the start tile, sonar2 the end tile, so each sees its point closest.
 */
export function sonarFacing(
  cell: { col: number; row: number },
  cols: number,
  rows: number,
  name: SonarSpec["name"],
): SonarSpec {
  const x = cell.col + 0.5;
  const y = cell.row + 0.5;
  const walls: Array<[number, SonarSpec]> = [
    [y, { name, x, y: 0, facing: "s" }],
    [cols - x, { name, x: cols, y, facing: "w" }],
    [rows - y, { name, x, y: rows, facing: "n" }],
    [x, { name, x: 0, y, facing: "e" }],
  ];
  walls.sort((a, b) => a[0] - b[0]);
  return (walls[0] as [number, SonarSpec])[1];
}

function withSonar(scene: Scene, sonar: SonarSpec): SonarSpec[] {
  const others = scene.sonars.filter((s) => s.name !== sonar.name);
  const legacyName = scene.sonars.find((s) => s.name === sonar.name)?.legacyName;
  if (legacyName) sonar = { ...sonar, legacyName };
  return sonar.name === "sonar1" ? [sonar, ...others] : [...others, sonar];
}

type Changed = { scene: Scene; selected: ItemRef | null };

function change(scene: Scene, selected: ItemRef | null, cmd: EditCommand): Changed {
  const { cols, rows } = scene.room;
  const same = { scene, selected };
  const mapItem: MapItem = (list, index, f) => {
    const o = scene[list][index];
    if (!o) return same;
    const next = f(o);
    if (JSON.stringify(next) === JSON.stringify(o)) return same;
    const items = (scene[list] as Scene[typeof list][number][]).with(index, next);
    return { scene: { ...scene, [list]: items }, selected };
  };
  const cell = (x: number, y: number) => ({
    col: clamp(Math.floor(x), 0, cols - 1),
    row: clamp(Math.floor(y), 0, rows - 1),
  });
  const unchangedIf = (next: Scene) =>
    JSON.stringify(next) === JSON.stringify(scene) ? same : { scene: next, selected };

  switch (cmd.type) {
    case "load":
    case "select":
      return same;
    case "renameRoom":
      return cmd.name === scene.name ? same : { scene: { ...scene, name: cmd.name }, selected };
    case "resizeRoom": {
      const c = Math.round(cmd.cols);
      const r = Math.round(cmd.rows);
      if (!(c >= 2 && r >= 2 && c <= 400 && r <= 400) || (c === cols && r === rows)) return same;
      // What sat at the old corner stays at the corner; the rest stays where it is (and may now be outside).
      const endAtCorner = scene.end.col === cols - 1 && scene.end.row === rows - 1;
      const end = endAtCorner ? { col: c - 1, row: r - 1 } : scene.end;
      const sonars = scene.sonars.map((s) => {
        const fixed = s.name === "sonar1" ? scene.robot : end;
        const was = sonarFacing(s.name === "sonar1" ? scene.robot : scene.end, cols, rows, s.name);
        return JSON.stringify(s) === JSON.stringify(was) ? sonarFacing(fixed, c, r, s.name) : s;
      });
      return { scene: { ...scene, room: { ...scene.room, cols: c, rows: r }, end, sonars }, selected };
    }
    case "addFurniture": {
      const index = scene.staticObstacles.length;
      const o = {
        name: freeName(scene, "furniture"),
        x: Math.floor(cols / 2) - 1,
        y: Math.floor(rows / 2) - 1,
        w: 1,
        h: 1,
      };
      return {
        scene: { ...scene, staticObstacles: [...scene.staticObstacles, o] },
        selected: { kind: "static", index },
      };
    }
    case "addMoving": {
      const index = scene.movingObstacles.length;
      const x = Math.max(0, cols - 2) + 0.1;
      const o = {
        name: freeName(scene, "moving"),
        w: 0.8,
        h: 0.8,
        speed: 0.5,
        path: [
          { x, y: 0.1 },
          { x, y: round(rows / 2 + 0.1) },
        ],
      };
      return {
        scene: { ...scene, movingObstacles: [...scene.movingObstacles, o] },
        selected: { kind: "moving", index },
      };
    }
    case "moveTo":
      return moveTo(scene, selected, cmd.ref, cmd.x, cmd.y, cmd.free, {
        mapItem,
        cell,
        unchangedIf,
      });
    case "moveBy": {
      const at = position(scene, cmd.ref);
      if (!at) return same;
      return change(scene, selected, {
        type: "moveTo",
        ref: cmd.ref,
        x: at.x + cmd.dx,
        y: at.y + cmd.dy,
        free: true,
      });
    }
    case "resizeTo": {
      const side = (v: number) => Math.max(MIN_SIDE, cmd.free ? round(v) : Math.max(1, Math.round(v)));
      const size = { w: Math.min(side(cmd.w), cols), h: Math.min(side(cmd.h), rows) };
      if (cmd.ref.kind === "static")
        return mapItem("staticObstacles", cmd.ref.index, (o) => ({ ...o, ...size }));
      if (cmd.ref.kind === "moving" || cmd.ref.kind === "waypoint")
        return mapItem("movingObstacles", cmd.ref.index, (o) => ({ ...o, ...size }));
      return same;
    }
    case "resizeBy": {
      const box =
        cmd.ref.kind === "static"
          ? scene.staticObstacles[cmd.ref.index]
          : cmd.ref.kind === "moving"
            ? scene.movingObstacles[cmd.ref.index]
            : undefined;
      if (!box) return same;
      return change(scene, selected, {
        type: "resizeTo",
        ref: cmd.ref,
        w: box.w + cmd.dw,
        h: box.h + cmd.dh,
        free: true,
      });
    }
    case "setName":
      if (cmd.ref.kind === "static")
        return mapItem("staticObstacles", cmd.ref.index, (o) => ({ ...o, name: cmd.name }));
      if (cmd.ref.kind === "moving")
        return mapItem("movingObstacles", cmd.ref.index, (o) => ({ ...o, name: cmd.name }));
      return same;
    case "setFacing":
      if (cmd.ref.kind === "robot")
        return unchangedIf({ ...scene, robot: { ...scene.robot, facing: cmd.facing } });
      if (cmd.ref.kind === "sonar") {
        const ref = cmd.ref;
        return unchangedIf({
          ...scene,
          sonars: scene.sonars.map((s) => (s.name === ref.name ? { ...s, facing: cmd.facing } : s)),
        });
      }
      return same;
    case "setActive":
      return mapItem("staticObstacles", cmd.index, (o) => {
        const { activeMs: _old, ...rest } = o;
        return cmd.activeMs ? { ...rest, activeMs: cmd.activeMs } : rest;
      });
    case "setSpeed":
      return mapItem("movingObstacles", cmd.index, (o) => ({ ...o, speed: cmd.speed }));
    case "addWaypoint": {
      const o = scene.movingObstacles[cmd.index];
      const last = o?.path.at(-1);
      if (!o || !last) return same;
      // one tile on from the last point, back towards the middle when that would leave the room
      const x = last.x + 1 + o.w <= cols ? round(last.x + 1) : round(Math.max(0, last.x - 1));
      const changed = mapItem("movingObstacles", cmd.index, (m) => ({
        ...m,
        path: [...m.path, { x, y: last.y }],
      }));
      return { ...changed, selected: { kind: "waypoint", index: cmd.index, point: o.path.length } };
    }
    case "remove":
      return remove(scene, selected, cmd.ref);
  }
}

/** Where an item is: a box's top-left corner, a tile's top-left corner, a sonar's own point. */
export function position(scene: Scene, ref: ItemRef): { x: number; y: number } | null {
  switch (ref.kind) {
    case "static": {
      const o = scene.staticObstacles[ref.index];
      return o ? { x: o.x, y: o.y } : null;
    }
    case "moving":
    case "waypoint": {
      const p = scene.movingObstacles[ref.index]?.path[ref.kind === "moving" ? 0 : ref.point];
      return p ? { x: p.x, y: p.y } : null;
    }
    case "robot":
      return { x: scene.robot.col, y: scene.robot.row };
    case "end":
      return { x: scene.end.col, y: scene.end.row };
    case "sonar": {
      const s = scene.sonars.find((so) => so.name === ref.name);
      return s ? { x: s.x, y: s.y } : null;
    }
  }
}

/** A change to one obstacle of one list, or `same` when there is no such obstacle or nothing changes. */
type MapItem = <K extends "staticObstacles" | "movingObstacles">(
  list: K,
  index: number,
  f: (o: Scene[K][number]) => Scene[K][number],
) => Changed;

interface Helpers {
  mapItem: MapItem;
  cell: (x: number, y: number) => { col: number; row: number };
  unchangedIf: (next: Scene) => Changed;
}

function moveTo(
  scene: Scene,
  selected: ItemRef | null,
  ref: ItemRef,
  x: number,
  y: number,
  free: boolean,
  h: Helpers,
): Changed {
  const { cols, rows } = scene.room;
  // A box keeps inside the room while it is dragged (it may still end up outside when the room shrinks).
  const inRoom = (w: number, hh: number) => ({
    x: clamp(place(x, free), 0, Math.max(0, cols - w)),
    y: clamp(place(y, free), 0, Math.max(0, rows - hh)),
  });
  switch (ref.kind) {
    case "static":
      return h.mapItem("staticObstacles", ref.index, (o) => ({ ...o, ...inRoom(o.w, o.h) }));
    case "moving":
      // the whole path moves with its first point
      return h.mapItem("movingObstacles", ref.index, (o) => {
        const first = o.path[0] as { x: number; y: number };
        const to = inRoom(o.w, o.h);
        return {
          ...o,
          path: o.path.map((p) => ({ x: round(p.x + to.x - first.x), y: round(p.y + to.y - first.y) })),
        };
      });
    case "waypoint":
      return h.mapItem("movingObstacles", ref.index, (o) => ({
        ...o,
        path: o.path.with(ref.point, inRoom(o.w, o.h)),
      }));
    case "robot": {
      const at = h.cell(x + 0.5, y + 0.5);
      const robot = { ...scene.robot, ...at };
      return h.unchangedIf({
        ...scene,
        robot,
        start: at,
        sonars: withSonar(scene, sonarFacing(at, cols, rows, "sonar1")),
      });
    }
    case "end": {
      const at = h.cell(x + 0.5, y + 0.5);
      return h.unchangedIf({
        ...scene,
        end: at,
        sonars: withSonar(scene, sonarFacing(at, cols, rows, "sonar2")),
      });
    }
    case "sonar": {
      const s = scene.sonars.find((so) => so.name === ref.name);
      if (!s) return { scene, selected };
      // sonars sit on tile centres or tile edges when snapped
      const snap = (v: number, max: number) => clamp(free ? round(v) : Math.round(v * 2) / 2, 0, max);
      return h.unchangedIf({
        ...scene,
        sonars: withSonar(scene, { ...s, x: snap(x, cols), y: snap(y, rows) }),
      });
    }
  }
}

function remove(scene: Scene, selected: ItemRef | null, ref: ItemRef): Changed {
  const same = { scene, selected };
  if (ref.kind === "static" && scene.staticObstacles[ref.index])
    return {
      scene: { ...scene, staticObstacles: scene.staticObstacles.toSpliced(ref.index, 1) },
      selected: null,
    };
  if (ref.kind === "moving" && scene.movingObstacles[ref.index])
    return {
      scene: { ...scene, movingObstacles: scene.movingObstacles.toSpliced(ref.index, 1) },
      selected: null,
    };
  if (ref.kind === "waypoint") {
    const o = scene.movingObstacles[ref.index];
    // a path needs two points: the last two stay
    if (!o || o.path.length <= 2) return same;
    const next = { ...o, path: o.path.toSpliced(ref.point, 1) };
    return {
      scene: { ...scene, movingObstacles: scene.movingObstacles.with(ref.index, next) },
      selected: { kind: "moving", index: ref.index },
    };
  }
  return same;
}
