/**
 * The memory of the drive searches over (tile, heading) states: allocated once per plan and handed on
 * from a tour to its repairs (a repair is a few short searches: allocating 4 × tiles × 4 entries each time
 * made its time the garbage collector's).
 */
export class DriveScratch {
  readonly seen: Uint32Array;
  readonly parent: Int32Array;
  readonly via: Uint8Array;
  readonly queue: Int32Array;
  readonly path: Int32Array;
  /** the search generation: `seen[s] === gen` marks a state reached by the search under way */
  gen = 0;

  constructor(readonly states: number) {
    this.seen = new Uint32Array(states);
    this.parent = new Int32Array(states);
    this.via = new Uint8Array(states);
    this.queue = new Int32Array(states);
    this.path = new Int32Array(states);
  }
}
