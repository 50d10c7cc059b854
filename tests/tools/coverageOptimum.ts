import { createRequire } from "node:module";
import type { Highs } from "highs";

import { FACINGS } from "../../shared/tiles.js";
import type { CoverageRoom } from "../../server/cleaner/planner/lowerBound.js";

/** What the solver proved about a room. */
export interface CoverageOptimum {
  /**
   * The fewest moves (forward + backward + 90° turns) of any route that enters every tile and ends on the
   * end tile, when `exact`; otherwise the best lower bound the solver proved before its limits.
   */
  readonly moves: number;
  /** true when `moves` is the optimum: the solver's route is one connected walk and no gap is left */
  readonly exact: boolean;
  /** the linear relaxation of the same model with every cut found: a lower bound on its own */
  readonly lpRelaxation: number;
  /** the greedy route's moves, the upper bound the model starts from */
  readonly greedy: number;
}

export interface OptimumLimits {
  /** seconds the solver may spend on each model it solves (default: no limit, so a slow machine changes
   * only how long it takes, never the answer) */
  readonly seconds?: number;
}

/** HiGHS's model status code for a proven optimum */
const OPTIMAL = 7;
const DC = [0, 1, 0, -1] as const;
const DR = [-1, 0, 1, 0] as const;

// highs types its loader as an ES default export of a CommonJS package, which TypeScript's NodeNext cannot
// call; its CommonJS build is the loader itself
const loadHighs = createRequire(import.meta.url)("highs") as () => Promise<Highs>;
let solver: Promise<Highs> | undefined;

/** An arc of the state graph: from state `from` to state `to`, one move. */
interface Arc {
  readonly from: number;
  readonly to: number;
  /** the tile entered when the move changes tile (forward/backward), −1 for a turn */
  readonly enters: number;
}

/** The room's state graph: state 4·tile + facing, the four moves of `npm run simulate` as arcs. */
function stateGraph(room: CoverageRoom): {
  tiles: number;
  arcs: Arc[];
  start: number;
  ends: number[];
  startTile: number;
} {
  const rows = room.tiles.length;
  const cols = Math.max(0, ...room.tiles.map((r) => r.length));
  const ids = new Int32Array(cols * rows).fill(-1);
  let tiles = 0;
  room.tiles.forEach((line, r) => {
    for (let c = 0; c < line.length; c++) if (line[c] === "1") ids[r * cols + c] = tiles++;
  });
  const id = (c: number, r: number): number =>
    c < 0 || r < 0 || c >= cols || r >= rows ? -1 : (ids[r * cols + c] as number);
  const arcs: Arc[] = [];
  for (let r = 0; r < rows; r++)
    for (let c = 0; c < cols; c++) {
      const t = id(c, r);
      if (t < 0) continue;
      for (let f = 0; f < 4; f++) {
        const from = 4 * t + f;
        const ahead = id(c + (DC[f] as number), r + (DR[f] as number));
        const behind = id(c - (DC[f] as number), r - (DR[f] as number));
        if (ahead >= 0) arcs.push({ from, to: 4 * ahead + f, enters: ahead });
        if (behind >= 0) arcs.push({ from, to: 4 * behind + f, enters: behind });
        arcs.push({ from, to: 4 * t + ((f + 1) & 3), enters: -1 });
        arcs.push({ from, to: 4 * t + ((f + 3) & 3), enters: -1 });
      }
    }
  const startTile = id(room.start.col, room.start.row);
  if (startTile < 0)
    throw new RangeError(`the start (${room.start.col},${room.start.row}) is not a tile to clean`);
  const endTile = id(room.end.col, room.end.row);
  const ends = endTile >= 0 ? [0, 1, 2, 3].map((f) => 4 * endTile + f) : [...Array(4 * tiles).keys()];
  return { tiles, arcs, start: 4 * startTile + FACINGS.indexOf(room.start.facing), ends, startTile };
}

/**
 * An upper bound: from where the robot stands, drive (breadth-first in the state graph) to the nearest
 * state on a tile not yet entered, until none is left, then to the end. Simple on purpose: it only caps
 * the model (no optimal route is longer), it is not a planner.
 */
function greedyRoute(tiles: number, arcs: readonly Arc[], start: number, ends: readonly number[]): number {
  const out: number[][] = Array.from({ length: 4 * tiles }, () => []);
  for (const a of arcs) (out[a.from] as number[]).push(a.to);
  const entered = new Uint8Array(tiles);
  entered[start >> 2] = 1;
  let left = tiles - 1;
  const isEnd = new Uint8Array(4 * tiles);
  for (const e of ends) isEnd[e] = 1;
  let at = start;
  let moves = 0;
  const dist = new Int32Array(4 * tiles);
  for (;;) {
    const goal = (s: number): boolean => (left > 0 ? entered[s >> 2] === 0 : isEnd[s] === 1);
    if (left === 0 && goal(at)) return moves;
    dist.fill(-1);
    dist[at] = 0;
    const queue = [at];
    let found = -1;
    for (let i = 0; i < queue.length && found < 0; i++) {
      const s = queue[i] as number;
      for (const t of out[s] as number[])
        if (dist[t] === -1) {
          dist[t] = (dist[s] as number) + 1;
          if (goal(t)) {
            found = t;
            break;
          }
          queue.push(t);
        }
    }
    if (found < 0) throw new Error("no route covers the room (its tiles are not connected)");
    moves += dist[found] as number;
    at = found;
    if (left > 0) {
      // the path may have crossed other tiles not yet entered; counting only the goal keeps this an upper
      // bound (the route is real, it just plans its next goal as if those were still to do)
      entered[found >> 2] = 1;
      left--;
    }
  }
}

/**
 * The cuts a route to `tile` must cross when the relaxation `x` sends less than one unit there, from a
 * maximum flow (capacities x) from the start to the tile's four states: the states the start still reaches
 * in the residual graph, and the complement of those that still reach the tile (each a set holding the
 * start and not the tile: every route leaves it). Null when a whole unit gets through.
 */
function tileCuts(
  states: number,
  arcs: readonly Arc[],
  x: readonly number[],
  start: number,
  tile: number,
): Uint8Array[] | null {
  const sink = states;
  const heads: number[] = [];
  const caps: number[] = [];
  const adj: number[][] = Array.from({ length: states + 1 }, () => []);
  const link = (from: number, to: number, cap: number): void => {
    adj[from]?.push(heads.length);
    heads.push(to);
    caps.push(cap);
    adj[to]?.push(heads.length);
    heads.push(from);
    caps.push(0);
  };
  arcs.forEach((a, i) => {
    if ((x[i] as number) > 1e-9) link(a.from, a.to, x[i] as number);
  });
  for (let f = 0; f < 4; f++) link(4 * tile + f, sink, 2);
  let flow = 0;
  const via = new Int32Array(states + 1);
  for (;;) {
    via.fill(-1);
    via[start] = -2;
    const queue = [start];
    for (let i = 0; i < queue.length && via[sink] === -1; i++)
      for (const e of adj[queue[i] as number] as number[])
        if ((caps[e] as number) > 1e-9 && via[heads[e] as number] === -1) {
          via[heads[e] as number] = e;
          queue.push(heads[e] as number);
        }
    if (via[sink] === -1) break;
    let push = 1 - flow;
    for (let v = sink; v !== start; v = heads[(via[v] as number) ^ 1] as number)
      push = Math.min(push, caps[via[v] as number] as number);
    for (let v = sink; v !== start; v = heads[(via[v] as number) ^ 1] as number) {
      caps[via[v] as number] = (caps[via[v] as number] as number) - push;
      caps[(via[v] as number) ^ 1] = (caps[(via[v] as number) ^ 1] as number) + push;
    }
    flow += push;
    if (flow >= 1 - 1e-6) return null;
  }
  const sourceSide = new Uint8Array(states);
  for (let v = 0; v < states; v++) if (via[v] !== -1) sourceSide[v] = 1;
  // the states that still reach the sink in the residual graph; the other side of that cut holds the start
  const toSink = new Uint8Array(states + 1);
  toSink[sink] = 1;
  const back = [sink];
  for (let i = 0; i < back.length; i++)
    for (const e of adj[back[i] as number] as number[]) {
      const u = heads[e] as number;
      if ((caps[e ^ 1] as number) > 1e-9 && toSink[u] === 0) {
        toSink[u] = 1;
        back.push(u);
      }
    }
  const sinkSide = new Uint8Array(states);
  for (let v = 0; v < states; v++) sinkSide[v] = toSink[v] === 1 ? 0 : 1;
  return [sourceSide, sinkSide];
}

/**
 * The exact optimum of the coverage problem the lower bound is about, from a real MILP solver (HiGHS,
 * compiled to WebAssembly): the reference heuristics are judged by on rooms of up to about 8×8.
 *
 * Model: one integer variable per move of the (tile, facing) state graph (how often the route makes it),
 * one binary per end state; flow balance at every state (the route leaves the start once and stops on one
 * end state); every tile but the start's entered at least once. Its relaxation is strengthened by cuts
 * from maximum flows (every tile must be reached from the start by one whole unit). The integer model is
 * then solved; when its moves are one walk from the start it is a route (an Euler walk: balanced and
 * connected), and no route is shorter. Otherwise the parts apart get cuts and it is solved again, and as a
 * last resort a flow formulation keeps the route in one piece. docs/performance.md, "The reference optimum".
 */
export async function coverageOptimum(
  room: CoverageRoom,
  limits: OptimumLimits = {},
): Promise<CoverageOptimum> {
  const { tiles, arcs, start, ends, startTile } = stateGraph(room);
  const states = 4 * tiles;
  if (tiles === 1 && ends.includes(start)) return { moves: 0, exact: true, lpRelaxation: 0, greedy: 0 };
  const greedy = greedyRoute(tiles, arcs, start, ends);
  const highs = await (solver ??= loadHighs());
  const arcsOut: number[][] = Array.from({ length: states }, () => []);
  const arcsIn: number[][] = Array.from({ length: states }, () => []);
  const entering: number[][] = Array.from({ length: tiles }, () => []);
  arcs.forEach((a, i) => {
    (arcsOut[a.from] as number[]).push(i);
    (arcsIn[a.to] as number[]).push(i);
    if (a.enters >= 0 && a.enters !== a.from >> 2) (entering[a.enters] as number[]).push(i);
  });
  const isEnd = new Set(ends);
  const sum = (terms: readonly string[]): string => terms.join("\n + ");
  const diff = (plus: readonly string[], minus: readonly string[]): string =>
    `${sum(plus)}${minus.map((m) => `\n - ${m}`).join("")}`;
  const others = [...Array(states).keys()].filter((s) => s !== start);
  // the route: balance at every state, one end state, every tile entered
  const routeRows: string[] = [];
  for (let s = 0; s < states; s++) {
    const out = (arcsOut[s] as number[]).map((i) => `x${i}`);
    const into = (arcsIn[s] as number[]).map((i) => `x${i}`);
    routeRows.push(
      `b${s}: ${diff([...out, ...(isEnd.has(s) ? [`y${s}`] : [])], into)} = ${s === start ? 1 : 0}`,
    );
  }
  routeRows.push(`end: ${sum(ends.map((e) => `y${e}`))} = 1`);
  for (let t = 0; t < tiles; t++)
    if (t !== startTile)
      routeRows.push(`cover${t}: ${sum((entering[t] as number[]).map((i) => `x${i}`))} >= 1`);
  // connected: u_s = 1 when the route leaves s, and then one unit of flow reaches s from the start along
  // moves the route makes
  const flowRows: string[] = [];
  for (let s = 0; s < states; s++) {
    const out = (arcsOut[s] as number[]).map((i) => `x${i}`);
    if (s !== start) flowRows.push(`u${s}: ${diff([`${greedy} u${s}`], out)} >= 0`);
    const fOut = (arcsOut[s] as number[]).map((i) => `f${i}`);
    const fIn = (arcsIn[s] as number[]).map((i) => `f${i}`);
    flowRows.push(
      s === start
        ? `g${s}: ${diff(fOut, [...fIn, ...others.map((o) => `u${o}`)])} = 0`
        : `g${s}: ${diff(fIn, [...fOut, `u${s}`])} = 0`,
    );
  }
  arcs.forEach((_, i) => flowRows.push(`c${i}: ${diff([`${states} x${i}`], [`f${i}`])} >= 0`));
  const cuts: number[][] = [];
  const weighted: { into: number[]; within: number[] }[] = [];
  const model = (withFlow: boolean, integral: boolean): string =>
    [
      "Minimize",
      ` moves: ${sum(arcs.map((_, i) => `x${i}`))}`,
      "Subject To",
      ...routeRows.map((r) => ` ${r}`),
      ...cuts.map((c, k) => ` k${k}: ${sum(c.map((i) => `x${i}`))} >= 1`),
      ...weighted.map(
        (w, k) =>
          ` w${k}: ${diff(
            w.into.map((i) => `${greedy} x${i}`),
            w.within.map((i) => `x${i}`),
          )} >= 0`,
      ),
      ...(withFlow ? flowRows.map((r) => ` ${r}`) : []),
      "Bounds",
      ...arcs.map((_, i) => ` 0 <= x${i} <= ${greedy}`),
      ...ends.map((e) => ` 0 <= y${e} <= 1`),
      ...(withFlow ? others.map((o) => ` 0 <= u${o} <= 1`) : []),
      ...(integral
        ? [
            "Generals",
            ...arcs.map((_, i) => ` x${i}`),
            "Binaries",
            ...ends.map((e) => ` y${e}`),
            ...(withFlow ? others.map((o) => ` u${o}`) : []),
          ]
        : []),
      "End",
    ].join("\n");
  const solve = (
    text: string,
    read: (x: number[]) => void,
  ): { optimal: boolean; value: number; bound: number } => {
    const m = highs.createModel();
    try {
      m.options.set({ output_flag: false, mip_rel_gap: 0 });
      if (limits.seconds !== undefined) m.options.set("time_limit", limits.seconds);
      m.readModel({ format: "lp", data: text });
      const optimal = m.run().modelStatus === OPTIMAL;
      if (optimal) {
        const value = m.getSolution().colValue;
        read(arcs.map((_, i) => value[m.getColByName(`x${i}`)] as number));
      }
      const bound = text.includes("Generals") ? Number(m.info.get("mip_dual_bound")) : NaN;
      return { optimal, value: optimal ? m.getObjectiveValue() : NaN, bound };
    } finally {
      m.dispose();
    }
  };
  // 1. The relaxation, strengthened: every tile must be reached from the start by a whole unit of route,
  // so each cut a maximum flow finds short of one unit is a constraint every route meets.
  let lp = NaN;
  const seen = new Set<string>();
  for (let round = 0; round < 1000; round++) {
    let x: number[] = [];
    const r = solve(model(false, false), (v) => (x = v));
    if (!r.optimal) throw new Error("the relaxation did not solve");
    lp = r.value;
    const before = cuts.length;
    for (let t = 0; t < tiles; t++) {
      if (t === startTile) continue;
      for (const side of tileCuts(states, arcs, x, start, t) ?? []) {
        const crossing = arcs.flatMap((a, i) => (side[a.from] === 1 && side[a.to] === 0 ? [i] : []));
        const key = crossing.join(",");
        if (seen.has(key)) continue;
        seen.add(key);
        cuts.push(crossing);
      }
    }
    if (cuts.length === before) break;
  }
  // 2. The integer route without the flow: when its moves are one walk from the start, it is the optimum
  // (an Euler walk: balanced and connected); each part apart from the start gets a cut every route meets
  // (every route of at most the greedy route's moves, which an optimal one is).
  for (let round = 0; round < 200; round++) {
    let x: number[] = [];
    const r = solve(model(false, true), (v) => (x = v));
    if (!r.optimal) break;
    const apart = partsApart(states, arcs, x, start);
    if (apart.length === 0) return { moves: Math.round(r.value), exact: true, lpRelaxation: lp, greedy };
    const mainTiles = new Set<number>([startTile]);
    const inApart = new Uint8Array(states);
    for (const part of apart) for (const v of part) inApart[v] = 1;
    arcs.forEach((a, i) => {
      if ((x[i] as number) > 0.5 && inApart[a.from] === 0) mainTiles.add(a.from >> 2).add(a.to >> 2);
    });
    for (const part of apart) {
      const partTiles = new Set(part.map((v) => v >> 2));
      if ([...partTiles].every((t) => !mainTiles.has(t))) {
        // tiles the walk never visits: every route enters them
        cuts.push(
          arcs.flatMap((a, i) => (!partTiles.has(a.from >> 2) && partTiles.has(a.to >> 2) ? [i] : [])),
        );
      } else {
        // states of tiles the walk does visit, in other facings: a route that uses a move among them must
        // enter them (no route is longer than the greedy one, so greedy · entries ≥ moves inside)
        const inside = new Set(part);
        const into: number[] = [];
        const within: number[] = [];
        arcs.forEach((a, i) => {
          if (inside.has(a.to)) (inside.has(a.from) ? within : into).push(i);
        });
        weighted.push({ into, within });
      }
    }
  }
  // 3. The whole model, with the flow that keeps the route in one piece.
  const r = solve(model(true, true), () => undefined);
  if (r.optimal) return { moves: Math.round(r.value), exact: true, lpRelaxation: lp, greedy };
  // out of time: the solver's proven bound (at least the relaxation's) is still one no route beats
  const proven = Number.isFinite(r.bound) ? Math.max(lp, r.bound) : lp;
  return { moves: Math.ceil(proven - 1e-6), exact: false, lpRelaxation: lp, greedy };
}

/** The states of the `used` moves that are not weakly connected to `start`, one list per part. */
function partsApart(
  states: number,
  arcs: readonly Arc[],
  used: readonly number[],
  start: number,
): number[][] {
  const parent = Int32Array.from({ length: states }, (_, i) => i);
  const find = (i: number): number => {
    while (parent[i] !== i) {
      parent[i] = parent[parent[i] as number] as number;
      i = parent[i] as number;
    }
    return i;
  };
  const touched = new Uint8Array(states);
  arcs.forEach((a, i) => {
    if ((used[i] as number) < 0.5) return;
    touched[a.from] = 1;
    touched[a.to] = 1;
    parent[find(a.from)] = find(a.to);
  });
  const groups = new Map<number, number[]>();
  for (let s = 0; s < states; s++) {
    if (touched[s] === 0 || find(s) === find(start)) continue;
    const g = groups.get(find(s)) ?? [];
    g.push(s);
    groups.set(find(s), g);
  }
  return [...groups.values()];
}
