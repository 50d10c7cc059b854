import type { MicroResult } from "./plannerMicro.js";
import { fixed, isWallTimed, median, pct, type Row, type Strategy, type Target } from "./benchRow.js";

/** The 2018 system on the public scenes (issue 4), replayed with one 200 ms command per move. */
const FIGURES_2018: Record<string, { moves?: number; bumps?: number; cleaned?: number; reachable?: number }> =
  {
    "tests/bench/scenes/public/empty-8x8.json": { moves: 86 },
    "tests/bench/scenes/public/seed-empty-8x8.json": { moves: 88 },
    "tests/bench/scenes/public/fixed-8x8.json": { moves: 197, bumps: 16 },
    "tests/bench/scenes/public/unreachable-end-6x6.json": { moves: 79 },
    "tests/bench/scenes/public/mobile-8x8.json": { cleaned: 61, reachable: 62 },
  };

/** Issue 4's targets: coverage, default against seed and 2018, the planner's p99s, the 20x20 run's wall time. */
export function targets(
  rows: Row[],
  micro: Array<{ file: string; strategy: Strategy; result: MicroResult }>,
): Target[] {
  const out: Target[] = [];
  const get = (file: string, s: Strategy) => rows.find((r) => r.file === file && r.strategy === s);
  const files = [...new Set(rows.map((r) => r.file))];
  for (const file of files) {
    const d = get(file, "default");
    const s = get(file, "seed");
    if (!d || !s || d.result.outcome === "refused" || s.result.outcome === "refused") continue;
    const { cleaned, reachable } = d.result.cells;
    out.push({
      what: `${file}: default cleans every reachable tile`,
      met: cleaned === reachable,
      detail: `${cleaned} of ${reachable} (${pct(cleaned, reachable)}); seed ${s.result.cells.cleaned}`,
    });
    const ratio = d.result.moves.total / s.result.moves.total;
    if (d.kind === "empty")
      out.push({
        what: `${file}: default never more moves than seed (empty room)`,
        met: d.result.moves.total <= s.result.moves.total,
        detail: `${d.result.moves.total} vs ${s.result.moves.total} (×${fixed(ratio)})`,
      });
    else if (d.kind === "furnished")
      out.push({
        what: `${file}: default ≤ 0.6× seed's moves (${d.kind})`,
        met: ratio <= 0.6,
        detail: `${d.result.moves.total} vs ${s.result.moves.total} (×${fixed(ratio)}; limit ${Math.floor(0.6 * s.result.moves.total)})`,
      });
    const old = FIGURES_2018[file];
    if (d.kind === "furnished" && old?.moves !== undefined)
      out.push({
        what: `${file}: default ≤ 0.6× the 2018 moves`,
        met: d.result.moves.total <= 0.6 * old.moves,
        detail: `${d.result.moves.total} vs 2018's ${old.moves} (×${fixed(d.result.moves.total / old.moves)}; limit ${Math.floor(0.6 * old.moves)})`,
      });
    if (old) {
      const within = (ours: number, theirs: number) => Math.abs(ours - theirs) <= 0.1 * theirs;
      const parts: string[] = [];
      let met = true;
      if (old.moves !== undefined) {
        met &&= within(s.result.moves.total, old.moves);
        parts.push(
          `moves ${s.result.moves.total} vs ${old.moves} (${pct(s.result.moves.total - old.moves, old.moves)})`,
        );
      }
      if (old.bumps !== undefined) {
        met &&= within(s.result.bumps, old.bumps);
        parts.push(`bumps ${s.result.bumps} vs ${old.bumps}`);
      }
      if (old.cleaned !== undefined) {
        met &&= within(s.result.cells.cleaned, old.cleaned);
        parts.push(
          `cleaned ${s.result.cells.cleaned}/${s.result.cells.reachable} vs ${old.cleaned}/${old.reachable}`,
        );
      }
      out.push({ what: `${file}: seed within 10% of 2018`, met, detail: parts.join(", ") });
    }
  }
  const fifty = rows.find((r) => r.size === "50x50" && r.strategy === "default");
  if (fifty)
    out.push({
      what: `planner p99 ≤ 2 ms per call on 50×50 (whole system, default)`,
      met: fifty.result.planner.p99Ms <= 2,
      detail: `p99 ${fifty.result.planner.p99Ms} ms over ${fifty.result.planner.calls} calls, max ${fifty.result.planner.maxMs} ms`,
    });
  for (const m of micro.filter((x) => x.strategy === "default")) {
    const limit = m.file.includes("200x200") ? 20 : 2;
    out.push({
      what: `planner p99 ≤ ${limit} ms per call (micro-benchmark, ${m.file}, default)`,
      met: m.result.planner.p99Ms <= limit,
      detail: `p99 ${m.result.planner.p99Ms} ms over ${m.result.planner.calls} calls, max ${m.result.planner.maxMs} ms`,
    });
  }
  for (const r of rows.filter(isWallTimed)) {
    const runs = r.wallRunsMs ?? [r.result.wallTimeMs];
    const ms = median(runs);
    out.push({
      what: `${r.file} (default, first run) simulates to the end in ≤ 1 s wall (median of ${runs.length} runs)`,
      met: ms <= 1000 && ["done", "stopped"].includes(r.result.outcome),
      detail: `${fixed(ms / 1000)} s (${runs.map((v) => fixed(v / 1000)).join(", ")}; ${r.result.outcome})`,
    });
  }
  return out;
}
