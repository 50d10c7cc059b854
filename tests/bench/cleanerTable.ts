import { fixed, type Row } from "./benchRow.js";

/** The bench's table: one line per scene and strategy, with the bound and the floor beside the moves. */

export function table(rows: Row[]): string {
  const head = [
    "scene",
    "strategy",
    "outcome",
    "cleaned",
    "moves",
    "moves/tile",
    "turns",
    "bumps",
    "sim s",
    "wall s",
    "p99 ms",
    "def/seed",
    "bound",
    "×bound",
    "floor",
    "×floor",
  ];
  const seedMoves = new Map(
    rows.filter((r) => r.strategy === "seed").map((r) => [r.file, r.result.moves.total]),
  );
  const lines = rows.map((r) => {
    const x = r.result;
    const seed = seedMoves.get(r.file) ?? 0;
    const ratio = r.strategy === "default" && seed > 0 ? x.moves.total / seed : null;
    return [
      r.file.replace(/^tests\/bench\/scenes\//, "bench/").replace(/^sim\/scenes\//, "sim/"),
      r.strategy,
      x.outcome === "done" ? "done" : x.outcome === "stopped" ? `stopped:${x.reason ?? ""}` : x.outcome,
      `${x.cells.cleaned}/${x.cells.reachable}`,
      String(x.moves.total),
      fixed(x.moves.total / Math.max(1, x.cells.reachable)),
      String(x.moves.turnLeft + x.moves.turnRight),
      String(x.bumps),
      fixed(x.simTimeMs / 1000, 1),
      fixed(x.wallTimeMs / 1000, 2),
      fixed(x.planner.p99Ms, 3),
      ratio === null ? "" : fixed(ratio),
      String(r.bound.moves),
      fixed(x.moves.total / r.bound.moves),
      // the floor is for runs without a map: only the first run is judged by it
      r.floor === null ? "" : String(r.floor.moves),
      r.floor === null || r.strategy !== "default" ? "" : fixed(x.moves.total / r.floor.moves),
    ];
  });
  const all = [head, ...lines];
  const widths = head.map((_, i) => Math.max(...all.map((l) => (l[i] ?? "").length)));
  return all.map((l) => l.map((c, i) => c.padEnd(widths[i] ?? 0)).join("  ")).join("\n");
}
