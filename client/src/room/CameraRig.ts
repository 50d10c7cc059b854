import { PerspectiveCamera, Vector3 } from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import type { CameraKeyAction } from "./cameraKeys.js";

export type CameraMode = "top" | "follow";

const FOV = 50;

/**
 * The camera and its OrbitControls (drag to orbit, right-drag or two fingers to pan, wheel or pinch to
 * zoom; keys through `apply`). "top" looks straight down on the whole room; "follow" starts behind the
 * robot and then moves with it, keeping whatever angle the user orbits to. `reset` goes back to the
 * mode's starting view. `onChange` fires whenever the user moves the camera, so the view can draw.
 */
export class CameraRig {
  readonly camera = new PerspectiveCamera(FOV, 1, 0.05, 2000);
  readonly controls: OrbitControls;
  private mode: CameraMode = "top";
  private cols = 8;
  private rows = 8;
  private readonly followed = new Vector3();
  private viewHeightPx = 1;
  private bottomPadPx = 0;

  constructor(dom: HTMLElement, onChange: () => void) {
    this.controls = new OrbitControls(this.camera, dom);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.controls.maxPolarAngle = Math.PI / 2 - 0.05;
    // "start" comes with the first touch of a drag, "change" with every step of it.
    this.controls.addEventListener("start", onChange);
    this.controls.addEventListener("change", onChange);
  }

  get current(): CameraMode {
    return this.mode;
  }

  setRoom(cols: number, rows: number): void {
    this.cols = cols;
    this.rows = rows;
    if (this.mode === "top") this.topView();
  }

  /**
   * The drawing's size in CSS pixels; `bottomPadPx` is a band at the bottom that the top view keeps the
   * room out of (the tools drawn over the view's corner sit there).
   */
  setViewport(width: number, height: number, bottomPadPx = 0): void {
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.viewHeightPx = height;
    this.bottomPadPx = Math.min(bottomPadPx, height / 3);
    if (this.mode === "top") this.topView();
  }

  /** Switch mode; `robot` is the robot's world position and `headingRad` its rotation about y. */
  setMode(mode: CameraMode, robot: Vector3, headingRad: number): void {
    this.mode = mode;
    if (mode === "top") return this.topView();
    this.stopEasing();
    const behind = new Vector3(0, 0, 3.4).applyAxisAngle(new Vector3(0, 1, 0), headingRad);
    this.controls.target.copy(robot);
    this.camera.position.copy(robot).add(behind).setY(3);
    this.followed.copy(robot);
    this.controls.update();
  }

  /** Back to the current mode's starting view, forgetting every orbit, pan and zoom. */
  reset(robot: Vector3, headingRad: number): void {
    this.setMode(this.mode, robot, headingRad);
  }

  apply(action: Exclude<CameraKeyAction, { kind: "reset" }>): void {
    switch (action.kind) {
      case "pan":
        return this.controls.pan(action.dx, action.dy);
      case "orbit":
        this.controls.rotateLeft(action.left);
        this.controls.rotateUp(action.up);
        this.controls.update();
        return;
      case "zoom":
        return action.factor > 1
          ? this.controls.dollyIn(action.factor)
          : this.controls.dollyOut(1 / action.factor);
    }
  }

  /** Once per frame, before rendering; true while the camera is still moving (easing out, following). */
  update(robot: Vector3): boolean {
    if (this.mode === "follow") {
      const delta = robot.clone().sub(this.followed);
      this.camera.position.add(delta);
      this.controls.target.add(delta);
      this.followed.copy(robot);
    }
    return this.controls.update();
  }

  /** Where the camera is and what it looks at, in world units. */
  get pose(): { position: [number, number, number]; target: [number, number, number] } {
    const { x, y, z } = this.camera.position;
    const t = this.controls.target;
    return { position: [x, y, z], target: [t.x, t.y, t.z] };
  }

  dispose(): void {
    this.controls.dispose();
  }

  /**
   * Drop what a drag left to ease out: with damping off, one update applies the rest at once and clears it,
   * so a new starting view is not pushed off by an old drag.
   */
  private stopEasing(): void {
    this.controls.enableDamping = false;
    this.controls.update();
    this.controls.enableDamping = true;
  }

  private topView(): void {
    this.stopEasing();
    const margin = 1.6;
    const half = Math.tan((FOV * Math.PI) / 360);
    // The room fits in the view's height less the bottom band, and is lifted by half the band.
    const free = (this.viewHeightPx - this.bottomPadPx) / this.viewHeightPx;
    const height = Math.max(
      (this.rows + margin * 2) / 2 / (half * free),
      (this.cols + margin * 2) / 2 / (half * Math.max(this.camera.aspect, 0.1)),
    );
    const unitsPerPx = (2 * height * half) / this.viewHeightPx;
    const cx = this.cols / 2;
    const cz = this.rows / 2 + (this.bottomPadPx / 2) * unitsPerPx;
    this.controls.target.set(cx, 0, cz);
    // A hair of tilt toward the viewer keeps "up" defined for OrbitControls and puts north at the top.
    this.camera.position.set(cx, height, cz + height * 0.001);
    this.controls.update();
  }
}
