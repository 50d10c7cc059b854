import { runGeneratedRoom } from "./runGeneratedRoom.js";

/**
 * A child process of `npm run bench`: runs the generated rooms it is given (argv[2], JSON: seed and ball of
 * each; pure session + World, no I/O) and sends each row back, so the rooms run on every core, not one.
 */
const jobs = JSON.parse(process.argv[2] ?? "[]") as Array<{ seed: number; ball: boolean }>;
for (const job of jobs) process.send?.(runGeneratedRoom(job.seed, job.ball));
process.disconnect?.();
