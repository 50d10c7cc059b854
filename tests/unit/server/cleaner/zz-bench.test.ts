import { test } from "vitest";
import { runScripted, roomOf } from "/work/main/tests/unit/server/cleaner/session/scriptedRobot.js";
import { defaultStrategy } from "/work/main/server/cleaner/planner/strategies/default.js";
import { seedStrategy } from "/work/main/server/cleaner/planner/strategies/seed.js";
const names = { S: "shelf", T: "table", P: "plant" };
const worlds: Record<string, string[]> = {
  empty: Array(8).fill("........"),
  fixed: [".....S..", ".....S..", "..TT.S..", "..TT....", "........", "......P.", "........", "........"],
  lshape: ["......xxxx","......xxxx","......xxxx","..xx..xxxx","..........","..........","..........",".........."],
  furnished: ["...xxx....","..........",".........x",".........x",
              "....xx...x","....xx....", ".x.....x..","..........","..........",".........."],
};
// random worlds
let seed = 42; const rnd = () => ((seed = (seed * 1103515245 + 12345) & 0x7fffffff) / 0x7fffffff);
for (let k = 0; k < 40; k++) {
  const w = 8 + Math.floor(rnd() * 8), h = 8 + Math.floor(rnd() * 6); const g = Array.from({ length: h }, () => Array(w).fill("."));
  const nb = 2 + Math.floor(rnd() * 5); for (let b = 0; b < nb; b++) { const bw = 1 + Math.floor(rnd() * 3), bh = 1 + Math.floor(rnd() * 2); const x = Math.floor(rnd() * (w - bw)), y = Math.floor(rnd() * (h - bh)); for (let i = 0; i < bw; i++) for (let j = 0; j < bh; j++) if (!(x+i===0&&y+j===0) && !(x+i===w-1&&y+j===h-1)) g[y + j]![x + i] = "x"; }
  worlds["rand" + k] = g.map((r) => r.join(""));
}
test("bench", () => {
  const EL = Number(process.env.EL ?? 0);
  const variants: Record<string, () => any> = {
    seed: () => seedStrategy,
  };
  
  for (const mr of [1, 3])
    variants[`mr${mr}`] = () => defaultStrategy({ maxRechecks: mr });
  const rows: string[] = [];
  for (const [vn, mk] of Object.entries(variants)) {
    let tot = 0; let time = 0; const parts: string[] = [];
    for (const [wn, world] of Object.entries(worlds)) {
      const room = roomOf(world[0]!.length, world.length);
      const r = runScripted({ room, world, names, bumpElapsedMs: EL, strategy: mk() });
      const ok = r.session.phase === "done";
      tot += r.moves.length; time += (r.session.endedAt ?? 0) - (r.session.startedAt ?? 0); (globalThis as any).T = ((globalThis as any).T ?? 0); parts.push(`${wn}:${r.moves.length}/${r.session.map.count("1")}${ok ? "" : "!" + r.session.phase}`);
    }
    rows.push(`${vn.padEnd(24)} total ${tot} time ${Math.round(time / 1000)}  ${parts.slice(0, 4).join(" ")}`);
  }
  console.log(rows.join("\n"));
});
