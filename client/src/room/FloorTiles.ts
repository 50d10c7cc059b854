import {
  Color,
  Group,
  InstancedMesh,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  PlaneGeometry,
  type Object3D,
} from "three";
import { tileColor } from "./tileColors.js";

const TILE_GAP = 0.06;

/**
 * The floor: one instanced quad per tile (a 400×400 room stays one draw call), coloured by the cleaner's map
 * (RobotState.map rows of 0/1/x/t/p), over a darker base that shows as the grout between tiles. Unlit, so a
 * tile shows exactly its legend colour (and the floor, most of the picture, is cheap to draw).
 */
export class FloorTiles {
  readonly object: Object3D;
  private readonly tiles: InstancedMesh;
  private readonly color = new Color();
  private lastMap = "";

  constructor(
    private readonly cols: number,
    private readonly rows: number,
  ) {
    const group = new Group();
    group.name = "floor";
    const base = new Mesh(new PlaneGeometry(cols, rows), new MeshBasicMaterial({ color: "#5b5347" }));
    base.rotation.x = -Math.PI / 2;
    base.position.set(cols / 2, -0.002, rows / 2);
    group.add(base);

    const quad = new PlaneGeometry(1 - TILE_GAP, 1 - TILE_GAP);
    quad.rotateX(-Math.PI / 2);
    this.tiles = new InstancedMesh(quad, new MeshBasicMaterial({ color: "#ffffff" }), cols * rows);
    const place = new Matrix4();
    for (let row = 0; row < rows; row++) {
      for (let col = 0; col < cols; col++) {
        this.tiles.setMatrixAt(row * cols + col, place.makeTranslation(col + 0.5, 0, row + 0.5));
      }
    }
    group.add(this.tiles);
    this.object = group;
    this.update([]);
  }

  /** Colour the tiles from map rows; missing rows or characters are drawn as not cleaned. */
  update(map: readonly string[]): void {
    const key = map.join("\n");
    if (key === this.lastMap && this.tiles.instanceColor) return;
    this.lastMap = key;
    for (let row = 0; row < this.rows; row++) {
      const line = map[row] ?? "";
      for (let col = 0; col < this.cols; col++) {
        this.tiles.setColorAt(row * this.cols + col, this.color.set(tileColor(line[col] ?? "0")));
      }
    }
    if (this.tiles.instanceColor) this.tiles.instanceColor.needsUpdate = true;
  }
}
