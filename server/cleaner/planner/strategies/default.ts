import { FACING_DELTA, type Pose } from "../../../../shared/tiles.js";
import { plan } from "../astar.js";
import { nearest } from "../nearest.js";
import { DEFAULT_COSTS, type MoveCosts, type Path } from "../Path.js";
import { reachable } from "../reachable.js";
import type { TileMap } from "../TileMap.js";
import type { GoalStrategy, StrategyInput, StrategyOutcome } from "./GoalStrategy.js";
import { Lanes } from "./Lanes.js";
import { RecheckPolicy } from "./RecheckPolicy.js";

export interface DefaultStrategyOptions {
  costs?: MoveCosts;
  maxRechecks?: number;
  recheckBackoffMs?: number;
  lanePenalty?: number;
  straight?: boolean;
  alpha?: number;
  recheckPenalty?: number;
  inPlace?: boolean;
}

const ZERO = "0".charCodeAt(0);
const SUSPECT = "p".charCodeAt(0);
const CLEAN = "1".charCodeAt(0);

interface Tuning {
  W: number;
  alpha: number;
  P0: number;
  straight: boolean;
  inPlace: boolean;
}

function decide(path: Path, pose: Pose, map: TileMap): StrategyOutcome["decision"] {
  const end = path.poses[path.poses.length - 1] ?? pose;
  return { kind: "goal", goal: { col: end.col, row: end.row }, path, recheck: map.get(end) === "p" };
}

function nextGoal(input: StrategyInput, map: TileMap, lanes: Lanes, rechecks: RecheckPolicy, costs: MoveCosts, t: Tuning): StrategyOutcome["decision"] | null {
  const { pose, memory, now } = input;
  const { cols, cells } = map;
  const { dc, dr } = FACING_DELTA[pose.facing];
  const ahead = { col: pose.col + dc, row: pose.row + dr };
  const aheadState = map.contains(ahead) ? map.get(ahead) : null;
  if (t.straight && lanes.runsAlong(pose.facing) && aheadState === "0") {
    const path = plan(map, pose, ahead, costs);
    if (path) return decide(path, pose, map);
  }
  // a 0 behind suspected tiles is not known to be reachable: re-check them first
  const mask = reachable(map, pose, (code) => code === ZERO || code === CLEAN);
  let first = Infinity;
  for (let i = 0; i < cells.length; i++)
    if (mask[i] === 1 && cells.charCodeAt(i) === ZERO) first = Math.min(first, lanes.laneOf(i % cols, (i / cols) | 0));
  const suspects = cells.includes("p") ? 1 : 0;
  if (first === Infinity && t.inPlace && aheadState === "t") {
    const until = rechecks.dueAt(memory.ledger, map.index(ahead));
    if (until > now) return { kind: "wait", until };
  }
  if (first === Infinity && suspects === 0) return null;
  const path = nearest(
    map,
    pose,
    (i, g) => {
      const code = cells.charCodeAt(i);
      if (code === SUSPECT) return g + t.P0;
      if (code !== ZERO || mask[i] !== 1) return Infinity;
      const c = i % cols;
      let open = 0;
      if (c > 0 && cells.charCodeAt(i - 1) === ZERO) open++;
      if (c < cols - 1 && cells.charCodeAt(i + 1) === ZERO) open++;
      if (cells.charCodeAt(i - cols) === ZERO) open++;
      if (cells.charCodeAt(i + cols) === ZERO) open++;
      return g + t.W * (lanes.laneOf(c, (i / cols) | 0) - first) + t.alpha * open;
    },
    costs,
  );
  return path ? decide(path, pose, map) : null;
}

export function defaultStrategy(options: DefaultStrategyOptions = {}): GoalStrategy {
  const costs = options.costs ?? { ...DEFAULT_COSTS, suspect: 2 };
  const rechecks = new RecheckPolicy(options.maxRechecks ?? 3, options.recheckBackoffMs ?? 2000);
  const tuning: Tuning = {
    W: options.lanePenalty ?? 0,
    alpha: options.alpha ?? 0.5,
    P0: options.recheckPenalty ?? 4,
    straight: options.straight ?? true,
    inPlace: options.inPlace ?? true,
  };
  return {
    name: "default",
    costs,
    rechecks,
    next(input: StrategyInput): StrategyOutcome {
      const { memory, now } = input;
      const lanes = Lanes.forRoom(input.room);
      let map = rechecks.recheckDue(input.map, memory.ledger, now).map;
      for (;;) {
        const decision = nextGoal(input, map, lanes, rechecks, costs, tuning);
        if (decision) return { map, memory, decision };
        const due = rechecks.recheckDue(map, memory.ledger, now);
        if (due.rechecked === 0)
          return { map, memory, decision: due.nextDue === null ? { kind: "done" } : { kind: "wait", until: due.nextDue } };
        map = due.map;
      }
    },
  };
}
