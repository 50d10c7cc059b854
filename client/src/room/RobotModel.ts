import { ConeGeometry, CylinderGeometry, Group, Mesh, MeshLambertMaterial, type Object3D } from "three";
import { headingToRotationY } from "./coords.js";
import { ROOM_PALETTE } from "./roomPalette.js";

const BODY_RADIUS = 0.4;
const BODY_HEIGHT = 0.22;

/** The robot: a round body one tile wide with a cone on top pointing where it heads. */
export class RobotModel {
  readonly object: Object3D;
  private tileX = 0;
  private tileY = 0;

  constructor() {
    const group = new Group();
    group.name = "robot";
    const body = new Mesh(
      new CylinderGeometry(BODY_RADIUS, BODY_RADIUS, BODY_HEIGHT, 40),
      new MeshLambertMaterial({ color: ROOM_PALETTE.robotBody }),
    );
    body.position.y = BODY_HEIGHT / 2 + 0.02;
    group.add(body);

    // Built facing -z (north); the group's rotation turns it to the heading.
    const marker = new Mesh(
      new ConeGeometry(0.13, 0.34, 20),
      new MeshLambertMaterial({ color: ROOM_PALETTE.robotHeading }),
    );
    marker.rotation.x = -Math.PI / 2;
    marker.position.set(0, BODY_HEIGHT + 0.08, -BODY_RADIUS * 0.45);
    marker.name = "heading";
    group.add(marker);
    this.object = group;
  }

  /** Centre in tile units, heading in degrees clockwise from north. */
  setPose(x: number, y: number, headingDeg: number): void {
    this.tileX = x;
    this.tileY = y;
    this.object.position.set(x, 0, y);
    this.object.rotation.y = headingToRotationY(headingDeg);
  }

  /** Where the robot is drawn, in tile units. */
  get position(): { x: number; y: number } {
    return { x: this.tileX, y: this.tileY };
  }
}
