import { RecordingStore, recordingStoreOf } from "../replay/RecordingStore.js";
import { RunRecorder } from "../replay/RunRecorder.js";
import { ConnectedComponent } from "./ConnectedComponent.js";
import type { FleetRobot, SystemContext } from "./SystemContext.js";

/**
 * Records every run of a robot's simulated room (docs/replay.md) into DATA_DIR/recordings: a tape on the
 * sim's runner (so it runs where the sim runs) and the robot's topics on the sim's account.
 */
export class RecorderComponent extends ConnectedComponent {
  private recorder: RunRecorder | null = null;
  private unprobe: (() => void) | null = null;

  constructor(
    ctx: SystemContext,
    private readonly robot: FleetRobot,
  ) {
    super(ctx, `sim-recorder-${robot.robot}`);
  }

  async start(): Promise<void> {
    const { config, log, wallClock } = this.ctx;
    const robot = this.robot.robot;
    const runner = this.ctx.sims.get(robot);
    if (!runner) throw new Error(`recorder-${robot}: the robot's sim does not run in this process`);
    const store = recordingStoreOf(config, log);
    this.recorder = new RunRecorder({
      robot,
      runner,
      bus: await this.connect("sim"),
      mapsDir: config.mapsDir,
      defaults: { strategy: config.strategy, useMap: config.useMap },
      wallNow: () => wallClock.now(),
      sink: (file, run) => store.save(RecordingStore.nameOf(run.robot, run.runStarted), file),
      logger: log.child({ component: "recorder", robot }),
    });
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
