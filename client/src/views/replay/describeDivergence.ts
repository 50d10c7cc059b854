import type { Divergence } from "../../../../sim/RunReplayer.js";

/**
 * A divergence in words: where the re-simulation first differs from the recording, and how ("the recording
 * has …, the replay gave …").
 */
export function describeDivergence(d: Divergence): string {
  return (
    `The replay differs from the recording at sim time ${(d.simTimeMs / 1000).toFixed(2)} s: ` +
    `the recording has ${describe(d.expected)}, the re-simulation gave ${describe(d.got)}. ` +
    "What follows that moment is the re-simulation's, not the recorded run."
  );
}

function describe(value: unknown): string {
  if (value === null || value === undefined) return "nothing more";
  if (typeof value !== "object") return JSON.stringify(value);
  const o = value as Record<string, unknown>;
  if (typeof o.type === "string") {
    const parts: string[] = [];
    if (typeof o.kind === "string") parts.push(o.kind);
    if (typeof o.id === "number") parts.push(`id ${o.id}`);
    if (typeof o.objectName === "string") parts.push(`into ${o.objectName}`);
    if (typeof o.name === "string") parts.push(o.name);
    if (typeof o.at === "number") parts.push(`at ${(o.at / 1000).toFixed(2)} s`);
    return `${o.type === "collision" ? "a bump" : `a ${o.type}`} (${parts.join(", ")})`;
  }
  if ("bumps" in o) return `${String(o.bumps)} bumps`;
  if ("visitedGrid" in o) return "another set of visited tiles";
  if ("finalPose" in o) {
    const p = o.finalPose as { x: number; y: number; facing: string };
    return `the robot ending at (${p.x.toFixed(2)}, ${p.y.toFixed(2)}) facing ${p.facing}`;
  }
  return JSON.stringify(value).slice(0, 200);
}
