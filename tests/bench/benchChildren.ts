import { fork } from "node:child_process";
import { fileURLToPath } from "node:url";
import { runGeneratedRoom, type GeneratedRow } from "./runGeneratedRoom.js";
import type { TourTimings } from "./tourTimings.js";

const GENERATED_WORKER = fileURLToPath(new URL("./generatedWorker.ts", import.meta.url));
const TOUR_WORKER = fileURLToPath(new URL("./tourWorker.ts", import.meta.url));

/**
 * Runs `file` as a child process of the bench with `args` and resolves with the messages it sent, once it
 * has exited 0. A child process, not a worker thread: it inherits tsx's loader through execArgv.
 */
function child<T>(file: string, args: string[]): Promise<T[]> {
  return new Promise((resolve, reject) => {
    const messages: T[] = [];
    const worker = fork(file, args, { stdio: ["ignore", "inherit", "inherit", "ipc"] });
    worker.on("message", (m: T) => messages.push(m));
    worker.on("error", reject);
    worker.on("exit", (code) =>
      code === 0 ? resolve(messages) : reject(new Error(`a bench worker (${file}) exited with ${code}`)),
    );
  });
}

/**
 * The generated rooms (pure session + World: first run, with the true map, seed), `count` of each kind,
 * spread over `workers` child processes (each room is pure and on its own; the rows come back in order).
 */
export async function runGenerated(count: number, workers: number): Promise<GeneratedRow[]> {
  const jobs = [false, true].flatMap((ball) =>
    Array.from({ length: count }, (_, i) => ({ seed: i + 1, ball })),
  );
  // no rooms, no child processes: two idle tsx starts beside `--only`'s scenes were seconds of CPU on 2 cores
  if (workers <= 1 || jobs.length === 0) return jobs.map((j) => runGeneratedRoom(j.seed, j.ball));
  const slices = Array.from({ length: workers }, (_, w) => jobs.filter((_, i) => i % workers === w));
  const done = await Promise.all(
    slices.map((slice) => child<GeneratedRow>(GENERATED_WORKER, [JSON.stringify(slice)])),
  );
  const key = (r: GeneratedRow) => `${r.ball ? 1 : 0}-${r.scene}`;
  const byKey = new Map(done.flat().map((r) => [key(r), r]));
  return jobs.map(
    (j) => byKey.get(`${j.ball ? 1 : 0}-${j.ball ? "mobile" : "furnished"}-${j.seed}`) as GeneratedRow,
  );
}

/** The known-map planner's timings on `file` (tourTimings), measured in a child process of their own. */
export async function tourTimingsApart(file: string): Promise<TourTimings> {
  const [timings] = await child<TourTimings>(TOUR_WORKER, [file]);
  if (timings === undefined) throw new Error(`the tour timing worker sent no timings for ${file}`);
  return timings;
}
