const SVG = "http://www.w3.org/2000/svg";

export interface Bar {
  value: number;
  color: string;
  /** said by the bar's tooltip and to screen readers */
  title: string;
}

function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

/**
 * A small bar chart in plain SVG: one bar per run, oldest left, a baseline and the top value labelled, both
 * axes named (`yTitle` up the left side; under the bars the first and last run's times, `xFirst`/`xLast`).
 * `label` is the chart's sentence for screen readers; every bar has a tooltip.
 */
export function barChart(
  bars: readonly Bar[],
  opts: { label: string; max: number; top: string; yTitle: string; xFirst: string; xLast: string },
): SVGSVGElement {
  const width = 320;
  const height = 136;
  const pad = { left: 58, right: 6, top: 10, bottom: 30 };
  const root = svg("svg", {
    viewBox: `0 0 ${width} ${height}`,
    role: "img",
    "aria-label": opts.label,
    class: "chart",
  });
  const plotW = width - pad.left - pad.right;
  const plotH = height - pad.top - pad.bottom;
  const max = opts.max > 0 ? opts.max : 1;
  const axis = svg("line", {
    x1: pad.left,
    y1: pad.top + plotH,
    x2: width - pad.right,
    y2: pad.top + plotH,
    class: "axis",
  });
  const topLine = svg("line", {
    x1: pad.left,
    y1: pad.top,
    x2: width - pad.right,
    y2: pad.top,
    class: "grid",
  });
  const topText = svg("text", { x: pad.left - 4, y: pad.top + 4, "text-anchor": "end", class: "tick" });
  topText.textContent = opts.top;
  const zero = svg("text", { x: pad.left - 4, y: pad.top + plotH + 4, "text-anchor": "end", class: "tick" });
  zero.textContent = "0";
  const yTitle = svg("text", {
    x: 0,
    y: 0,
    transform: `translate(10 ${pad.top + plotH / 2}) rotate(-90)`,
    "text-anchor": "middle",
    class: "axis-title",
  });
  yTitle.textContent = opts.yTitle;
  const base = pad.top + plotH;
  const xFirst = svg("text", { x: pad.left, y: base + 12, "text-anchor": "start", class: "tick" });
  xFirst.textContent = opts.xFirst;
  const xLast = svg("text", { x: width - pad.right, y: base + 12, "text-anchor": "end", class: "tick" });
  xLast.textContent = opts.xLast;
  const xTitle = svg("text", {
    x: pad.left + plotW / 2,
    y: base + 25,
    "text-anchor": "middle",
    class: "axis-title",
  });
  xTitle.textContent = "run start (24 h), oldest → newest";
  root.append(topLine, axis, topText, zero, yTitle, xFirst, xLast, xTitle);
  const slot = plotW / Math.max(bars.length, 1);
  bars.forEach((bar, i) => {
    const h = Math.max(1, (Math.min(bar.value, max) / max) * plotH);
    const w = Math.max(1, Math.min(slot * 0.7, 28));
    const rect = svg("rect", {
      x: pad.left + i * slot + (slot - w) / 2,
      y: pad.top + plotH - h,
      width: w,
      height: h,
      fill: bar.color,
    });
    const title = svg("title", {});
    title.textContent = bar.title;
    rect.append(title);
    root.append(rect);
  });
  return root;
}
