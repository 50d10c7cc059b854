import { test } from "vitest";
import { runScripted, roomOf } from "/work/main/tests/unit/server/cleaner/session/scriptedRobot.js";
import { defaultStrategy } from "/work/main/server/cleaner/planner/strategies/default.js";
import { seedStrategy } from "/work/main/server/cleaner/planner/strategies/seed.js";
test("perf", () => {
  for (const n of [50, 200]) for (const which of ["default"]) {
    let seed = 7; const rnd = () => ((seed = (seed * 1103515245 + 12345) & 0x7fffffff) / 0x7fffffff);
    const g = Array.from({ length: n }, () => Array(n).fill("."));
    for (let b = 0; b < n * n / 60; b++) { const bw = 1 + Math.floor(rnd() * 4), bh = 1 + Math.floor(rnd() * 3); const x = Math.floor(rnd() * (n - bw)), y = Math.floor(rnd() * (n - bh)); for (let i = 0; i < bw; i++) for (let j = 0; j < bh; j++) if (x+i+y+j > 2 && !(x+i===n-1&&y+j===n-1)) g[y + j]![x + i] = "x"; }
    const world = g.map((r) => r.join(""));
    const base = which === "seed" ? seedStrategy : defaultStrategy();
    const times: number[] = [];
    const slow: any[] = [];
    const strategy = { ...base, next(input: any) { const t0 = performance.now(); const o = base.next(input); const dt = performance.now() - t0; times.push(dt); if (dt > 30) slow.push([dt.toFixed(1), o.decision.kind, (o.decision as any).path?.cost, input.map.count("0"), input.map.count("t"), input.map.count("p")]); return o; } };
    const t0 = performance.now();
    const r = runScripted({ room: roomOf(n, n), world, bumpElapsedMs: 0, strategy, maxEvents: 2_000_000 });
    const wall = performance.now() - t0;
    times.sort((a, b) => a - b);
    const q = (p: number) => times[Math.floor(times.length * p)]!.toFixed(3);
    console.log(JSON.stringify(slow.slice(0, 20))); console.log(n, which, r.session.phase, "moves", r.moves.length, "calls", times.length, "p50", q(0.5), "p99", q(0.99), "max", times[times.length - 1]!.toFixed(2), "wall", wall.toFixed(0));
  }
}, 600_000);
