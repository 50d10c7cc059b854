import { PlaybackRecorder } from "../replay/PlaybackRecorder.js";
import { RecordingStore, recordingStoreOf } from "../replay/RecordingStore.js";
import { RunRecorder, type RunRecorderOptions } from "../replay/RunRecorder.js";
import { PerRobotComponent } from "./PerRobotComponent.js";
import type { FleetRobot, SystemContext } from "./SystemContext.js";

/**
 * Records every run of a robot (docs/replay.md) into DATA_DIR/recordings, on the sim's account. A
 * simulated robot's: a tape on the sim's runner (so it runs where the sim runs) and the robot's topics. A
 * physical robot's (ROBOT=physical, where its cleaner runs): its topics only, as a playback run.
 */
export class RecorderComponent extends PerRobotComponent {
  private recorder: RunRecorder | PlaybackRecorder | null = null;
  private unprobe: (() => void) | null = null;

  constructor(ctx: SystemContext, robot: FleetRobot) {
    super(ctx, robot, "sim-recorder");
  }

  async start(): Promise<void> {
    const { config, log, wallClock, clock } = this.ctx;
    const { robot, scene } = this.robot;
    const store = recordingStoreOf(config, log);
    const sink: RunRecorderOptions["sink"] = (file, run) =>
      store.save(RecordingStore.nameOf(run.robot, run.runStarted), file);
    const common = {
      robot,
      bus: await this.connect("sim"),
      wallNow: () => wallClock.now(),
      sink,
      logger: log.child({ component: "recorder", robot }),
    };
    const runner = this.ctx.sims.get(robot);
    if (config.robot === "physical") {
      this.recorder = new PlaybackRecorder({ ...common, scene, clock, defaultStrategy: config.strategy });
    } else {
      if (!runner) throw new Error(`recorder-${robot}: the robot's sim does not run in this process`);
      this.recorder = new RunRecorder({
        ...common,
        runner,
        mapsDir: config.mapsDir,
        defaults: { strategy: config.strategy, useMap: config.useMap },
      });
    }
    const recorder = this.recorder;
    this.unprobe = this.ctx.inFlight.addProbe(() => recorder.pending);
    await recorder.start();
  }

  protected async halt(): Promise<void> {
    await this.recorder?.stop();
    this.recorder = null;
    this.unprobe?.();
    this.unprobe = null;
  }
}
