import { Group, Scene as World, WebGLRenderer } from "three";
import type { Scene } from "../../../shared/scene.js";
import type { RobotState, SimSnapshot } from "../../../shared/state.js";
import { CameraRig, type CameraMode } from "./CameraRig.js";
import { FACING_HEADING } from "./coords.js";
import { disposeTree } from "./dispose.js";
import { FloorTiles } from "./FloorTiles.js";
import { LampBulb } from "./LampBulb.js";
import { lightRoom } from "./lighting.js";
import { MovingObstacles } from "./MovingObstacles.js";
import { PathLines } from "./PathLines.js";
import { RobotModel } from "./RobotModel.js";
import { buildRoomShell } from "./RoomShell.js";
import { roomFromState } from "./roomFromState.js";
import { SnapshotInterpolator } from "./SnapshotInterpolator.js";
import { SonarBeams } from "./SonarBeams.js";
import { StaticObstacles } from "./StaticObstacles.js";

/** Read-only figures for the browser tests (see testHook.ts). */
export interface RoomFigures {
  robot: { x: number; y: number };
  lastSnapshot: SimSnapshot | null;
  framesDrawn: number;
}

/**
 * The 3D room: the scene's floor, walls, furniture and sonars, the cleaner's map on the tiles, and the
 * simulated robot and moving obstacles, drawn at display rate between snapshots. It only shows what it is
 * given; it never talks to the network.
 */
export class RoomView {
  private renderer: WebGLRenderer | null = null;
  private rig: CameraRig | null = null;
  private observer: ResizeObserver | null = null;
  private frame = 0;
  private framesDrawn = 0;
  private readonly world = new World();
  private readonly layer = new Group();
  private readonly robot = new RobotModel();
  private readonly moving = new MovingObstacles();
  private readonly paths = new PathLines();
  private readonly interpolator = new SnapshotInterpolator();
  private floor: FloorTiles | null = null;
  private statics: StaticObstacles | null = null;
  private sonars: SonarBeams | null = null;
  private lamp: LampBulb | null = null;
  private scene: Scene | null = null;
  private sceneFromSim = false;
  private state: RobotState | null = null;
  /** a replay's instant, drawn as given (the player blends its frames itself); null: live snapshots */
  private direct: SimSnapshot | null = null;

  constructor(
    private readonly container: HTMLElement,
    private readonly now: () => number = () => performance.now(),
  ) {
    lightRoom(this.world);
    this.world.add(this.layer, this.robot.object, this.moving.object, this.paths.object);
  }

  /** Returns false when the browser cannot draw WebGL; the rest of the dashboard still works. */
  start(): boolean {
    if (this.renderer) return true;
    try {
      // preserveDrawingBuffer lets tests (and screenshots) read the canvas pixels after a frame. Multisampling
      // is skipped on high-density screens, where it costs the most and shows the least.
      this.renderer = new WebGLRenderer({
        antialias: window.devicePixelRatio < 2,
        preserveDrawingBuffer: true,
      });
    } catch {
      return false;
    }
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.container.append(this.renderer.domElement);
    this.rig = new CameraRig(this.container);
    if (this.scene) this.rig.setRoom(this.scene.room.cols, this.scene.room.rows);
    this.observer = new ResizeObserver(() => this.resize());
    this.observer.observe(this.container);
    this.resize();
    const loop = () => {
      this.frame = requestAnimationFrame(loop);
      this.draw();
    };
    this.frame = requestAnimationFrame(loop);
    return true;
  }

  stop(): void {
    cancelAnimationFrame(this.frame);
    this.observer?.disconnect();
    this.rig?.dispose();
    disposeTree(this.world);
    this.renderer?.dispose();
    this.renderer?.domElement.remove();
    this.renderer = null;
    this.rig = null;
  }

  /** The scene published by the simulator: the room is rebuilt around it. */
  setScene(scene: Scene): void {
    this.sceneFromSim = true;
    this.build(scene);
  }

  setState(state: RobotState): void {
    if (this.state?.startedAt !== state.startedAt) this.paths.clearTrail();
    this.state = state;
    // Until the simulator's scene arrives, the cleaner's map is enough to draw the floor.
    if (!this.sceneFromSim) {
      const guess = roomFromState(state);
      if (guess && (guess.room.cols !== this.scene?.room.cols || guess.room.rows !== this.scene.room.rows)) {
        this.build(guess);
      }
    }
    this.floor?.update(state.map);
    this.lamp?.set(state.lamp);
    this.paths.setPlan(state.pose, state.plan);
  }

  pushSnapshot(snapshot: SimSnapshot): void {
    this.interpolator.push(snapshot, this.now());
    this.showSensed(snapshot);
  }

  /**
   * A replay's instant (hook for the player, client/src/views/replay): drawn as given, with no blending
   * delay, which at 50× would put the robot seconds behind; `trail` (a seek) replaces the trail.
   */
  showSnapshot(snapshot: SimSnapshot, trail?: ReadonlyArray<{ x: number; y: number }>): void {
    this.direct = snapshot;
    this.showSensed(snapshot);
    if (!trail) return;
    this.paths.clearTrail();
    for (const p of trail) this.paths.addTrailPoint(p.x, p.y);
  }

  toggleCamera(): CameraMode {
    if (!this.rig) return "top";
    const next = this.rig.current === "top" ? "follow" : "top";
    this.rig.setMode(next, this.robot.object.position, this.robot.object.rotation.y);
    return next;
  }

  get figures(): RoomFigures {
    return {
      robot: this.robot.position,
      lastSnapshot: this.interpolator.latest(),
      framesDrawn: this.framesDrawn,
    };
  }

  private build(scene: Scene): void {
    this.scene = scene;
    disposeTree(this.layer);
    this.layer.clear();
    const { cols, rows } = scene.room;
    this.floor = new FloorTiles(cols, rows);
    this.statics = new StaticObstacles(scene.staticObstacles);
    this.sonars = new SonarBeams(scene.sonars, cols, rows);
    this.lamp = new LampBulb(cols);
    this.layer.add(
      this.floor.object,
      buildRoomShell(scene),
      this.statics.object,
      this.sonars.object,
      this.lamp.object,
    );
    const latest = this.interpolator.latest();
    if (latest) this.showSensed(latest);
    if (this.state) {
      this.floor.update(this.state.map);
      this.lamp.set(this.state.lamp);
    }
    this.rig?.setRoom(cols, rows);
  }

  /** What a snapshot says that is not motion: which furniture exists now, which sonar sees the robot. */
  private showSensed(snapshot: SimSnapshot): void {
    this.statics?.setActive(snapshot.activeStatics);
    this.sonars?.update(snapshot.sonars);
  }

  private draw(): void {
    if (!this.renderer || !this.rig) return;
    const sample = this.direct
      ? { robot: this.direct.robot, moving: this.direct.moving }
      : this.interpolator.sample(this.now());
    if (sample) {
      this.robot.setPose(sample.robot.x, sample.robot.y, sample.robot.heading);
      this.moving.update(sample.moving);
    } else {
      // No snapshot yet: draw the robot where the cleaner believes it is, or where the scene puts it.
      const pose = this.state?.pose ?? this.scene?.robot;
      if (pose) this.robot.setPose(pose.col + 0.5, pose.row + 0.5, FACING_HEADING[pose.facing]);
    }
    const { x, y } = this.robot.position;
    this.paths.addTrailPoint(x, y);
    this.rig.update(this.robot.object.position);
    this.renderer.render(this.world, this.rig.camera);
    this.framesDrawn++;
  }

  private resize(): void {
    if (!this.renderer || !this.rig) return;
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height, false);
    this.rig.setAspect(width / height);
  }
}
