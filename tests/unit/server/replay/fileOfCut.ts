import { RUN_FILE_FORMAT, RUN_FILE_VERSION, type RunFile } from "../../../../shared/runFile.js";
import { figures } from "../../../../server/replay/RunRecorder.js";
import type { TapeCut } from "../../../../server/replay/SimTape.js";

/** A stopped simulated run's file from a tape's cut, as the recorder would write it (for tests). */
export function fileOfCut(
  cut: TapeCut,
  run: { startT: number; endT: number; reason: string | null },
): RunFile {
  return {
    format: RUN_FILE_FORMAT,
    version: RUN_FILE_VERSION,
    kind: "simulated",
    robot: "ddr",
    recordedAt: 0,
    strategy: "default",
    settings: null,
    scene: cut.scene,
    savedMap: null,
    world: cut.world,
    timeline: cut.timeline,
    result: {
      outcome: "stopped",
      ...run,
      ...figures(cut.timeline),
      visitedGrid: cut.visitedGrid,
      finalPose: cut.finalPose,
    },
  };
}
