import {
  BufferAttribute,
  BufferGeometry,
  CircleGeometry,
  Group,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  Mesh,
  MeshBasicMaterial,
  type Object3D,
} from "three";
import { ROOM_PALETTE } from "./roomPalette.js";

const TRAIL_CAPACITY = 5000;
const TRAIL_STEP = 0.05; // tiles between two trail points
const TRAIL_HEIGHT = 0.012;
const PLAN_HEIGHT = 0.02;

/**
 * Two lines on the floor: the trail the drawn robot has left since the run began, and the cleaner's plan
 * (RobotState.plan), from the robot's tile through the tiles it will visit next, ending in a dot.
 */
export class PathLines {
  readonly object: Object3D;
  private readonly trailPositions = new Float32Array(TRAIL_CAPACITY * 3);
  private readonly trailGeometry = new BufferGeometry();
  private trailCount = 0;
  private lastX = Number.NaN;
  private lastY = Number.NaN;
  private readonly plan: Line;
  private readonly goal: Mesh;

  constructor() {
    const group = new Group();
    group.name = "paths";
    this.trailGeometry.setAttribute("position", new BufferAttribute(this.trailPositions, 3));
    this.trailGeometry.setDrawRange(0, 0);
    const trail = new Line(this.trailGeometry, new LineBasicMaterial({ color: ROOM_PALETTE.trail }));
    trail.name = "trail";
    trail.frustumCulled = false;
    group.add(trail);

    this.plan = new Line(
      new BufferGeometry(),
      new LineDashedMaterial({ color: ROOM_PALETTE.plan, dashSize: 0.25, gapSize: 0.12 }),
    );
    this.plan.name = "plan";
    this.plan.frustumCulled = false;
    group.add(this.plan);
    this.goal = new Mesh(new CircleGeometry(0.12, 20), new MeshBasicMaterial({ color: ROOM_PALETTE.plan }));
    this.goal.rotation.x = -Math.PI / 2;
    this.goal.visible = false;
    group.add(this.goal);
    this.object = group;
  }

  /** Extend the trail to the robot's drawn position (tile units); tiny moves are skipped. */
  addTrailPoint(x: number, y: number): void {
    if (Math.hypot(x - this.lastX, y - this.lastY) < TRAIL_STEP) return;
    if (this.trailCount === TRAIL_CAPACITY) {
      // Keep the newer half: a long run forgets where it started rather than growing without bound.
      const half = TRAIL_CAPACITY / 2;
      this.trailPositions.copyWithin(0, half * 3);
      this.trailCount = half;
    }
    this.trailPositions.set([x, TRAIL_HEIGHT, y], this.trailCount * 3);
    this.trailCount++;
    this.lastX = x;
    this.lastY = y;
    this.trailGeometry.setDrawRange(0, this.trailCount);
    const attribute = this.trailGeometry.getAttribute("position") as BufferAttribute;
    attribute.needsUpdate = true;
  }

  /** Replace the trail with these points (a replay seeking), keeping the newest when there are too many. */
  setTrail(points: ReadonlyArray<{ x: number; y: number }>): void {
    this.clearTrail();
    for (const p of points.slice(-TRAIL_CAPACITY)) this.addTrailPoint(p.x, p.y);
  }

  clearTrail(): void {
    this.trailCount = 0;
    this.lastX = Number.NaN;
    this.lastY = Number.NaN;
    this.trailGeometry.setDrawRange(0, 0);
  }

  /** `from` is the robot's tile; `cells` the planned tiles in order. */
  setPlan(from: { col: number; row: number }, cells: ReadonlyArray<{ col: number; row: number }>): void {
    const points = [from, ...cells].flatMap((c) => [c.col + 0.5, PLAN_HEIGHT, c.row + 0.5]);
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(new Float32Array(points), 3));
    this.plan.geometry.dispose();
    this.plan.geometry = geometry;
    this.plan.computeLineDistances();
    this.plan.visible = cells.length > 0;
    const last = cells[cells.length - 1];
    this.goal.visible = last !== undefined;
    if (last) this.goal.position.set(last.col + 0.5, PLAN_HEIGHT, last.row + 0.5);
  }
}
