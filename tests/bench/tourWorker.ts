import { loadSceneFile } from "../../sim/sceneLoader.js";
import { tourTimings } from "./tourTimings.js";

/**
 * A child process of `npm run bench`: times the known-map planner alone on the scene file it is given
 * (argv[2]) and sends the timings back. A process of its own, so the figures are the planner's, not the
 * bench's heap's: the bench process holds every scene's and generated room's results by then. First one
 * untimed plan and drive, as the scenes' runs warmed the JIT when the bench timed in its own process: the
 * first plan and drive of a process take about twice as long (docs/performance.md, "Measured").
 */
const file = process.argv[2];
if (file === undefined) throw new Error("tourWorker: the scene file is missing (argv[2])");
const scene = await loadSceneFile(file);
tourTimings(scene, 1, 20, 1);
process.send?.(tourTimings(scene));
process.disconnect?.();
