import type { RoomInfo } from "../../../../shared/scene.js";
import { FACINGS, type Cell, type Pose } from "../../../../shared/tiles.js";

/**
 * The order in which the default strategy sweeps the room's lanes (boustrophedon): lanes along the columns
 * ("col", the robot drives n/s) or along the rows ("row"), and each tile's place in that order. Chosen once
 * per run, from the room and the robot's pose at START, as the order that sweeps the empty room the
 * cheapest from that pose to the end-point: the room's furniture is not known, and an empty room is what
 * a sweep is planned for.
 */
export interface LanePlan {
  readonly axis: "col" | "row";
  /** per tile (`row * cols + col`): its segment's place in the sweep order, 0 first */
  readonly rank: Int32Array;
  /** the estimated moves of the whole sweep of the empty room, end-point included */
  readonly cost: number;
}

/** A stretch of one lane, swept in one go, either way: along positions `lo` to `hi` of lane `lane`. */
interface Segment {
  lane: number;
  lo: number;
  hi: number;
}

/** A pose in lane coordinates: `across` (the lane), `along` (in the lane), heading 0..3 as FACINGS. */
interface LanePose {
  across: number;
  along: number;
  heading: number;
}

/** The turns from heading `a` to heading `b` (0..3): 0, 1 or 2. */
function turns(a: number, b: number): number {
  const d = (b - a + 4) % 4;
  return d === 0 ? 0 : d === 2 ? 2 : 1;
}

/**
 * The exact cheapest drive across an empty grid, one move per tile and per 90° turn, from `from` to tile
 * (`across`, `along`), arriving with heading `heading` (null: any). An L of two straight legs is always a
 * cheapest shape on an empty grid; which leg first depends on the headings.
 */
function drive(
  from: LanePose,
  across: number,
  along: number,
  heading: number | null,
  dirs: Dirs,
): { cost: number; heading: number } {
  const dA = across - from.across;
  const dL = along - from.along;
  const legA = dA > 0 ? dirs.acrossPlus : dirs.acrossMinus;
  const legL = dL > 0 ? dirs.alongPlus : dirs.alongMinus;
  const legs: number[][] =
    dA === 0 && dL === 0
      ? [[]]
      : dA === 0
        ? [[legL]]
        : dL === 0
          ? [[legA]]
          : [
              [legA, legL],
              [legL, legA],
            ];
  let best = { cost: Infinity, heading: from.heading };
  for (const order of legs) {
    let h = from.heading;
    let cost = Math.abs(dA) + Math.abs(dL);
    for (const leg of order) {
      cost += turns(h, leg);
      h = leg;
    }
    if (heading !== null) {
      cost += turns(h, heading);
      h = heading;
    }
    if (cost < best.cost) best = { cost, heading: h };
  }
  return best;
}

/** The four headings in lane terms (indices into FACINGS). */
interface Dirs {
  alongPlus: number;
  alongMinus: number;
  acrossPlus: number;
  acrossMinus: number;
}

const DIRS: Record<LanePlan["axis"], Dirs> = {
  col: { alongPlus: 2, alongMinus: 0, acrossPlus: 1, acrossMinus: 3 },
  row: { alongPlus: 1, alongMinus: 3, acrossPlus: 2, acrossMinus: 0 },
};

/**
 * The moves to sweep `segments` in order on the empty room from `start`, each one entered at the end that
 * is cheaper to reach from where the last one ended, then the way to `end`.
 */
function sweepCost(
  start: LanePose,
  segments: readonly Segment[],
  end: { across: number; along: number },
  dirs: Dirs,
): number {
  let at = start;
  let cost = 0;
  for (const s of segments) {
    let best: { cost: number; pose: LanePose } | null = null;
    for (const [from, to] of [
      [s.lo, s.hi],
      [s.hi, s.lo],
    ] as const) {
      const heading = to > from ? dirs.alongPlus : to < from ? dirs.alongMinus : null;
      const there = drive(at, s.lane, from, heading, dirs);
      const c = there.cost + Math.abs(to - from);
      if (best === null || c < best.cost)
        best = { cost: c, pose: { across: s.lane, along: to, heading: there.heading } };
    }
    if (best === null) continue;
    cost += best.cost;
    at = best.pose;
  }
  return cost + drive(at, end.across, end.along, null, dirs).cost;
}

/** The candidate sweeps along one axis: the robot's lane (split where it stands) and the lanes either side. */
function candidates(lane: number, along: number, lanes: number, length: number): Segment[][] {
  const below = Array.from({ length: lane }, (_, i) => ({ lane: lane - 1 - i, lo: 0, hi: length - 1 }));
  const above = Array.from({ length: lanes - lane - 1 }, (_, i) => ({
    lane: lane + 1 + i,
    lo: 0,
    hi: length - 1,
  }));
  const whole: Segment = { lane, lo: 0, hi: length - 1 };
  const toLow: Segment = { lane, lo: 0, hi: along };
  const toHigh: Segment = { lane, lo: along, hi: length - 1 };
  const rest = (s: Segment): Segment | null =>
    s === toLow
      ? along < length - 1
        ? { lane, lo: along + 1, hi: length - 1 }
        : null
      : along > 0
        ? { lane, lo: 0, hi: along - 1 }
        : null;
  const out: Segment[][] = [];
  for (const [first, second] of [
    [below, above],
    [above, below],
  ] as const) {
    // the whole lane first; or the part on one side of the robot first, and the rest on the way from one
    // side of the room to the other, or last
    out.push([whole, ...first, ...second]);
    for (const part of [toLow, toHigh]) {
      const r = rest(part);
      if (r === null) out.push([part, ...first, ...second]);
      else out.push([part, ...first, r, ...second], [part, ...first, ...second, r]);
    }
  }
  return out;
}

function laneCoordinates(axis: LanePlan["axis"], c: Cell): { across: number; along: number } {
  return axis === "col" ? { across: c.col, along: c.row } : { across: c.row, along: c.col };
}

/**
 * The cheapest sweep of the empty room from `pose` to the room's end-point, over both axes and the ways to
 * split the robot's own lane. On a tie, columns (2018's order), then the order found first.
 */
export function planLanes(room: RoomInfo, pose: Pose): LanePlan {
  const { cols, rows } = room;
  let best: { axis: LanePlan["axis"]; segments: Segment[]; cost: number } | null = null;
  for (const axis of ["col", "row"] as const) {
    const dirs = DIRS[axis];
    const lanes = axis === "col" ? cols : rows;
    const length = axis === "col" ? rows : cols;
    const at = laneCoordinates(axis, pose);
    const start: LanePose = { ...at, heading: FACINGS.indexOf(pose.facing) };
    const end = laneCoordinates(axis, room.end);
    for (const segments of candidates(at.across, at.along, lanes, length)) {
      const cost = sweepCost(start, segments, end, dirs);
      if (best === null || cost < best.cost) best = { axis, segments, cost };
    }
  }
  const chosen = best as { axis: LanePlan["axis"]; segments: Segment[]; cost: number };
  const rank = new Int32Array(cols * rows);
  chosen.segments.forEach((s, i) => {
    for (let along = s.lo; along <= s.hi; along++) {
      const index = chosen.axis === "col" ? along * cols + s.lane : s.lane * cols + along;
      rank[index] = i;
    }
  });
  return { axis: chosen.axis, rank, cost: chosen.cost };
}
