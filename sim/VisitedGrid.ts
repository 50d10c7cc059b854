/**
 * Ground truth of what the robot has covered: a tile is visited once the robot's centre has entered it.
 * Rows are kept as strings and rebuilt only when they change, so a snapshot every tick stays cheap.
 */
export class VisitedGrid {
  private readonly cells: Uint8Array;
  private readonly rowCache: string[];
  private readonly dirty = new Set<number>();

  constructor(
    readonly cols: number,
    readonly rows: number,
  ) {
    this.cells = new Uint8Array(cols * rows);
    this.rowCache = Array.from({ length: rows }, () => "0".repeat(cols));
  }

  /** Mark the tile containing the point (x, y); points outside the floor are ignored. */
  markPoint(x: number, y: number): void {
    this.markCell(Math.floor(x), Math.floor(y));
  }

  /**
   * Mark every tile the centre crossed on a straight axis-aligned segment, so a coarse step (a fast robot, a
   * long tick) never skips a tile.
   */
  markSegment(x0: number, y0: number, x1: number, y1: number): void {
    const c0 = Math.floor(x0);
    const c1 = Math.floor(x1);
    const r0 = Math.floor(y0);
    const r1 = Math.floor(y1);
    if (r0 === r1) {
      for (let c = Math.min(c0, c1); c <= Math.max(c0, c1); c++) this.markCell(c, r0);
    } else if (c0 === c1) {
      for (let r = Math.min(r0, r1); r <= Math.max(r0, r1); r++) this.markCell(c0, r);
    } else {
      this.markCell(c0, r0);
      this.markCell(c1, r1);
    }
  }

  /** Mark the `1` tiles of rows as rowsAsStrings() gives them (a recording's starting state). */
  markRows(rows: readonly string[]): void {
    rows.forEach((line, r) => {
      for (let c = 0; c < line.length; c++) if (line[c] === "1") this.markCell(c, r);
    });
  }

  isVisited(col: number, row: number): boolean {
    return this.cells[row * this.cols + col] === 1;
  }

  /** Rows of 0/1, top row first. */
  rowsAsStrings(): string[] {
    for (const r of this.dirty) {
      let s = "";
      for (let c = 0; c < this.cols; c++) s += this.cells[r * this.cols + c] === 1 ? "1" : "0";
      this.rowCache[r] = s;
    }
    this.dirty.clear();
    return [...this.rowCache];
  }

  private markCell(col: number, row: number): void {
    if (col < 0 || row < 0 || col >= this.cols || row >= this.rows) return;
    const i = row * this.cols + col;
    if (this.cells[i] === 1) return;
    this.cells[i] = 1;
    this.dirty.add(row);
  }
}
