import type { RobotState } from "../../../shared/state.js";
import { mapChangesDrawing } from "../room/drawnChange.js";
import { tileColor } from "../room/tileColors.js";

const ARROW: Record<string, number> = { n: -Math.PI / 2, e: 0, s: Math.PI / 2, w: Math.PI };

/**
 * The cleaner's map in 2D (0/1/x/t/p, the legend's colours), with the start (S) and end (E) tiles, the plan
 * ahead and the robot. A canvas with a sentence for screen readers: how much is cleaned, how many obstacles.
 */
export class TileMap2D {
  private state: RobotState | null = null;
  private observer: ResizeObserver | null = null;

  constructor(private readonly canvas: HTMLCanvasElement) {}

  start(): void {
    this.observer = new ResizeObserver(() => this.draw());
    this.observer.observe(this.canvas);
  }

  stop(): void {
    this.observer?.disconnect();
    this.observer = null;
  }

  /** Draws the state; one that draws the same as the last (a new clock, new figures) costs nothing. */
  render(state: RobotState): void {
    const changed = mapChangesDrawing(this.state, state);
    this.state = state;
    if (!changed) return;
    const cells = state.map.join("");
    const count = (c: string) => cells.split(c).length - 1;
    const label =
      `Map of ${state.room}: ${count("1")} tiles cleaned, ${count("0")} not yet, ${count("x")} obstacles` +
      `${count("t") + count("p") ? `, ${count("t") + count("p")} to re-check` : ""}; ` +
      `the robot is at column ${state.pose.col}, row ${state.pose.row}, facing ${state.pose.facing}.`;
    if (this.canvas.getAttribute("aria-label") !== label) this.canvas.setAttribute("aria-label", label);
    this.draw();
  }

  private draw(): void {
    const s = this.state;
    const ctx = this.canvas.getContext("2d");
    if (!s || !ctx) return;
    const rows = s.map.length;
    const cols = s.map[0]?.length ?? 0;
    if (rows === 0 || cols === 0) return;
    const cssWidth = this.canvas.clientWidth || 300;
    const tile = Math.max(4, Math.floor(cssWidth / cols));
    const ratio = Math.min(window.devicePixelRatio || 1, 2);
    const width = tile * cols;
    const height = tile * rows;
    if (this.canvas.width !== width * ratio || this.canvas.height !== height * ratio) {
      this.canvas.width = width * ratio;
      this.canvas.height = height * ratio;
    }
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.clearRect(0, 0, width, height);
    s.map.forEach((row, r) => {
      for (let c = 0; c < cols; c++) {
        ctx.fillStyle = tileColor(row[c] ?? "0");
        ctx.fillRect(c * tile, r * tile, tile - 1, tile - 1);
      }
    });
    ctx.font = `bold ${Math.floor(tile * 0.5)}px system-ui, sans-serif`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillStyle = "#1d2330";
    ctx.fillText("S", (s.start.col + 0.5) * tile, (s.start.row + 0.5) * tile);
    ctx.fillText("E", (s.end.col + 0.5) * tile, (s.end.row + 0.5) * tile);
    ctx.fillStyle = "rgb(47 109 246 / 55%)";
    for (const p of s.plan) {
      ctx.beginPath();
      ctx.arc((p.col + 0.5) * tile, (p.row + 0.5) * tile, tile * 0.12, 0, Math.PI * 2);
      ctx.fill();
    }
    const x = (s.pose.col + 0.5) * tile;
    const y = (s.pose.row + 0.5) * tile;
    ctx.fillStyle = "#2f6df6";
    ctx.beginPath();
    ctx.arc(x, y, tile * 0.36, 0, Math.PI * 2);
    ctx.fill();
    const a = ARROW[s.pose.facing] ?? 0;
    ctx.fillStyle = "#fff";
    ctx.beginPath();
    ctx.moveTo(x + Math.cos(a) * tile * 0.3, y + Math.sin(a) * tile * 0.3);
    ctx.lineTo(x + Math.cos(a + 2.5) * tile * 0.2, y + Math.sin(a + 2.5) * tile * 0.2);
    ctx.lineTo(x + Math.cos(a - 2.5) * tile * 0.2, y + Math.sin(a - 2.5) * tile * 0.2);
    ctx.fill();
  }
}
