import { PerspectiveCamera, Vector3 } from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

export type CameraMode = "top" | "follow";

const FOV = 50;

/**
 * The camera and its OrbitControls (drag to orbit, wheel or pinch to zoom, arrow keys to pan once the view
 * has focus). "top" looks straight down on the whole room; "follow" starts behind the robot and then moves
 * with it, keeping whatever angle the user orbits to.
 */
export class CameraRig {
  readonly camera = new PerspectiveCamera(FOV, 1, 0.05, 2000);
  readonly controls: OrbitControls;
  private mode: CameraMode = "top";
  private cols = 8;
  private rows = 8;
  private readonly followed = new Vector3();

  constructor(dom: HTMLElement) {
    this.controls = new OrbitControls(this.camera, dom);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.controls.maxPolarAngle = Math.PI / 2 - 0.05;
    this.controls.listenToKeyEvents(dom);
  }

  get current(): CameraMode {
    return this.mode;
  }

  setRoom(cols: number, rows: number): void {
    this.cols = cols;
    this.rows = rows;
    if (this.mode === "top") this.topView();
  }

  setAspect(aspect: number): void {
    this.camera.aspect = aspect;
    this.camera.updateProjectionMatrix();
    if (this.mode === "top") this.topView();
  }

  /** Switch mode; `robot` is the robot's world position and `headingRad` its rotation about y. */
  setMode(mode: CameraMode, robot: Vector3, headingRad: number): void {
    this.mode = mode;
    if (mode === "top") return this.topView();
    const behind = new Vector3(0, 0, 3.4).applyAxisAngle(new Vector3(0, 1, 0), headingRad);
    this.controls.target.copy(robot);
    this.camera.position.copy(robot).add(behind).setY(3);
    this.followed.copy(robot);
    this.controls.update();
  }

  /** Once per frame, before rendering. */
  update(robot: Vector3): void {
    if (this.mode === "follow") {
      const delta = robot.clone().sub(this.followed);
      this.camera.position.add(delta);
      this.controls.target.add(delta);
      this.followed.copy(robot);
    }
    this.controls.update();
  }

  dispose(): void {
    this.controls.dispose();
  }

  private topView(): void {
    const margin = 1.6;
    const half = Math.tan((FOV * Math.PI) / 360);
    const height = Math.max(
      (this.rows + margin * 2) / 2 / half,
      (this.cols + margin * 2) / 2 / (half * Math.max(this.camera.aspect, 0.1)),
    );
    const cx = this.cols / 2;
    const cz = this.rows / 2;
    this.controls.target.set(cx, 0, cz);
    // A hair of tilt toward the viewer keeps "up" defined for OrbitControls and puts north at the top.
    this.camera.position.set(cx, height, cz + height * 0.001);
    this.controls.update();
  }
}
