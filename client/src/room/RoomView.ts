import { Group, Scene as World, WebGLRenderer } from "three";
import type { Scene } from "../../../shared/scene.js";
import type { RobotState, SimSnapshot } from "../../../shared/state.js";
import { h } from "../dom.js";
import { cameraKeyAction } from "./cameraKeys.js";
import { CameraRig, type CameraMode } from "./CameraRig.js";
import { FACING_HEADING } from "./coords.js";
import { disposeTree } from "./dispose.js";
import { snapshotChangesDrawing, stateChangesDrawing } from "./drawnChange.js";
import { FloorTiles } from "./FloorTiles.js";
import { LampBulb } from "./LampBulb.js";
import { lightRoom } from "./lighting.js";
import { MovingObstacles } from "./MovingObstacles.js";
import { PathLines } from "./PathLines.js";
import { RenderLoop } from "./RenderLoop.js";
import { RobotModel } from "./RobotModel.js";
import { buildRoomShell } from "./RoomShell.js";
import { roomFromState } from "./roomFromState.js";
import { RoomLegend } from "./RoomLegend.js";
import { SnapshotInterpolator } from "./SnapshotInterpolator.js";
import { SonarBeams } from "./SonarBeams.js";
import { StaticObstacles } from "./StaticObstacles.js";

/** Read-only figures for the browser tests and the client benchmark (see testHook.ts). */
export interface RoomFigures {
  robot: { x: number; y: number };
  lastSnapshot: SimSnapshot | null;
  framesDrawn: number;
  /** a frame is scheduled (false: the view is idle and draws nothing until something changes) */
  drawing: boolean;
  /** where the camera is and what it looks at, world units; null before start */
  camera: { position: [number, number, number]; target: [number, number, number] } | null;
}

/** The legend's open/closed choice is remembered per browser. */
const LEGEND_KEY = "ddr.room3d.legend";
/** Wider than this, the legend opens beside the drawing; narrower, under it. */
const WIDE_PX = 480;

/**
 * The 3D room: the scene's floor, walls, furniture and sonars, the cleaner's map on the tiles, and the
 * simulated robot and moving obstacles, blended between snapshots. It only shows what it is given; it never
 * talks to the network. It draws only when something changed (RenderLoop), and only while it is on screen:
 * idle, or scrolled away, it renders nothing.
 *
 * Two ways to feed it (the live dashboard uses the first, the replay player the second):
 *   live or playing: setScene(scene), then setState(state) and pushSnapshot(snapshot) as they come; motion
 *     is blended between snapshots by their arrival time (SnapshotInterpolator).
 *   replaying: setScene(scene), then setState(state) and showSnapshot(snapshot, trail?) for each instant the
 *     player computes: drawn exactly as given, without blending.
 * Inside its container it builds the canvas, a Legend and a Reset view button, and takes the keyboard when
 * the container has focus (cameraKeys.ts).
 */
export class RoomView {
  private renderer: WebGLRenderer | null = null;
  private rig: CameraRig | null = null;
  private observer: ResizeObserver | null = null;
  private visibility: IntersectionObserver | null = null;
  /** the drawing is on screen: off it (scrolled away, or another page shown) a frame renders nothing */
  private onScreen = true;
  private readonly loop = new RenderLoop(() => this.draw());
  /** frames actually rendered (a frame while the view is hidden moves the robot but renders nothing) */
  private rendered = 0;
  private stage: HTMLElement | null = null;
  private legend: RoomLegend | null = null;
  private abort: AbortController | null = null;
  /** the legend's first open/closed is chosen once the view has a width (it may start hidden) */
  private legendChosen = false;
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

  constructor(
    private readonly container: HTMLElement,
    private readonly now: () => number = () => performance.now(),
  ) {
    lightRoom(this.world);
    this.world.add(this.layer, this.robot.object, this.moving.object, this.paths.object);
  }

  /** Returns false when the browser cannot draw WebGL; the rest of the page still works. */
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
    const canvas = this.renderer.domElement;
    this.stage = h("div", { class: "room3d-stage" }, canvas);
    const reset = h("button", { type: "button", class: "room3d-tool" }, "Reset view");
    this.legend = new RoomLegend((open) => writeSetting(LEGEND_KEY, open ? "open" : "closed"));
    this.legendChosen = false;
    this.stage.append(h("div", { class: "room3d-tools" }, this.legend.button, reset));
    this.container.classList.add("room3d");
    this.container.append(this.stage);
    // The container is the one place that takes the keys, so it must be reachable with Tab.
    if (!this.container.hasAttribute("tabindex")) this.container.tabIndex = 0;
    if (!this.container.hasAttribute("aria-label"))
      this.container.setAttribute(
        "aria-label",
        "3D view of the room: drag to turn, scroll or pinch to zoom, arrow keys to pan, Shift+arrows to turn, + and - to zoom, 0 to reset",
      );
    this.abort = new AbortController();
    const { signal } = this.abort;
    reset.addEventListener("click", () => this.resetView(), { signal });
    this.container.addEventListener("keydown", (e) => this.onKey(e), { signal });
    this.rig = new CameraRig(canvas, () => this.loop.invalidate());
    if (this.scene) this.rig.setRoom(this.scene.room.cols, this.scene.room.rows);
    this.observer = new ResizeObserver(() => this.resize());
    this.observer.observe(this.container);
    this.observer.observe(this.stage);
    this.visibility = new IntersectionObserver((entries) => {
      const entry = entries[entries.length - 1];
      if (!entry) return;
      this.onScreen = entry.isIntersecting;
      // back on screen: what changed meanwhile is drawn now
      if (this.onScreen) this.loop.invalidate();
    });
    this.visibility.observe(this.stage);
    this.loop.start();
    this.resize();
    return true;
  }

  stop(): void {
    this.loop.stop();
    this.abort?.abort();
    this.observer?.disconnect();
    this.visibility?.disconnect();
    this.visibility = null;
    this.onScreen = true;
    this.rig?.dispose();
    disposeTree(this.world);
    this.renderer?.dispose();
    this.stage?.remove();
    this.legend?.panel.remove();
    this.container.classList.remove("room3d", "room3d--wide");
    this.renderer = null;
    this.rig = null;
    this.stage = null;
    this.legend = null;
  }

  /** The scene published by the simulator: the room is rebuilt around it. */
  setScene(scene: Scene): void {
    this.sceneFromSim = true;
    this.build(scene);
  }

  setState(state: RobotState): void {
    const changed = stateChangesDrawing(this.state, state);
    if (this.state?.startedAt !== state.startedAt) this.paths.clearTrail();
    this.state = state;
    // Until the simulator's scene arrives, the cleaner's map is enough to draw the floor.
    if (!this.sceneFromSim) {
      const guess = roomFromState(state);
      if (guess && (guess.room.cols !== this.scene?.room.cols || guess.room.rows !== this.scene.room.rows)) {
        this.build(guess);
      }
    }
    if (!changed) return;
    this.floor?.update(state.map);
    this.lamp?.set(state.lamp);
    this.paths.setPlan(state.pose, state.plan);
    this.loop.invalidate();
  }

  pushSnapshot(snapshot: SimSnapshot): void {
    const changed = snapshotChangesDrawing(this.interpolator.latest(), snapshot);
    this.interpolator.push(snapshot, this.now());
    if (!changed) return;
    this.showSensed(snapshot);
    this.loop.invalidate();
  }

  /**
   * A replay's instant (the player, client/src/views/replay, blends its frames itself): drawn as given at
   * once, with no blending delay, which at 50× would put the robot seconds behind; `trail` (a seek)
   * replaces the trail. A frame is drawn when the instant looks different from the last one shown.
   */
  showSnapshot(snapshot: SimSnapshot, trail?: ReadonlyArray<{ x: number; y: number }>): void {
    if (!trail && !snapshotChangesDrawing(this.interpolator.latest(), snapshot)) return;
    this.interpolator.jumpTo(snapshot, this.now());
    this.showSensed(snapshot);
    if (trail) this.paths.setTrail(trail);
    this.loop.invalidate();
  }

  toggleCamera(): CameraMode {
    if (!this.rig) return "top";
    const next = this.rig.current === "top" ? "follow" : "top";
    this.rig.setMode(next, this.robot.object.position, this.robot.object.rotation.y);
    this.loop.invalidate();
    return next;
  }

  /** Back to the camera mode's starting view (the whole room from above, or behind the robot). */
  resetView(): void {
    this.rig?.reset(this.robot.object.position, this.robot.object.rotation.y);
    this.loop.invalidate();
  }

  get figures(): RoomFigures {
    return {
      robot: this.robot.position,
      lastSnapshot: this.interpolator.latest(),
      framesDrawn: this.rendered,
      drawing: this.loop.busy,
      camera: this.rig?.pose ?? null,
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
    this.loop.invalidate();
  }

  /** What a snapshot says that is not motion: which furniture exists now, which sonar sees the robot. */
  private showSensed(snapshot: SimSnapshot): void {
    this.statics?.setActive(snapshot.activeStatics);
    this.sonars?.update(snapshot.sonars);
  }

  /** One frame; true while another is needed without news (the robot gliding, the camera easing). */
  private draw(): boolean {
    if (!this.renderer || !this.rig) return false;
    const now = this.now();
    const sample = this.interpolator.sample(now);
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
    const gliding = !this.interpolator.settled(now);
    // Off screen (scrolled away on a phone, or another page shown while the dashboard keeps its live link):
    // the robot and its trail move on, but nothing is rendered until the view is on screen again.
    if (!this.onScreen) return gliding;
    const cameraMoving = this.rig.update(this.robot.object.position);
    this.renderer.render(this.world, this.rig.camera);
    this.rendered++;
    return cameraMoving || gliding;
  }

  private resize(): void {
    if (!this.renderer || !this.rig || !this.stage || !this.legend) return;
    if (this.container.clientWidth === 0) return; // hidden: nothing to fit yet
    const wide = this.container.clientWidth >= WIDE_PX;
    this.container.classList.toggle("room3d--wide", wide);
    if (!this.legendChosen) {
      // Open unless the user closed it before; on a narrow view closed unless the user opened it before.
      const stored = readSetting(LEGEND_KEY);
      this.legend.setOpen(stored === null ? wide : stored === "open");
      this.legendChosen = true;
    }
    // Wide, the legend takes a column of the view; narrow (a phone), it goes under the view, so the
    // drawing keeps its whole size and the room is not shrunk to make room for words.
    const panel = this.legend.panel;
    if (wide && panel.parentElement !== this.container) this.container.append(panel);
    if (!wide && panel.previousElementSibling !== this.container) this.container.after(panel);
    const width = Math.max(1, this.stage.clientWidth);
    const height = Math.max(1, this.stage.clientHeight);
    // Resizing clears the canvas, so it is drawn again even when nothing else changed.
    this.renderer.setSize(width, height, false);
    // Keep the room clear of the tools in the corner: a band as tall as they are, plus their offset.
    const tools = this.stage.querySelector<HTMLElement>(".room3d-tools");
    this.rig.setViewport(width, height, tools ? height - tools.offsetTop + 6 : 0);
    this.loop.invalidate();
  }

  private onKey(event: KeyboardEvent): void {
    // Keys pressed on the buttons inside are theirs; modified keys belong to the browser.
    if (event.target !== this.container || event.altKey || event.ctrlKey || event.metaKey || !this.rig)
      return;
    const action = cameraKeyAction(event.key, event.shiftKey);
    if (!action) return;
    event.preventDefault();
    if (action.kind === "reset") this.resetView();
    else this.rig.apply(action);
    this.loop.invalidate();
  }
}

// Storage can be off (private mode, a sandboxed frame): the legend then simply is not remembered.
function readSetting(key: string): string | null {
  try {
    return window.localStorage.getItem(key);
  } catch {
    return null;
  }
}

function writeSetting(key: string, value: string): void {
  try {
    window.localStorage.setItem(key, value);
  } catch {
    // not remembered; nothing else depends on it
  }
}
