import type { RunOutcome, RunRecord } from "../../../shared/api.js";
import type { ApiClient } from "../ApiClient.js";
import { byId, h, say } from "../dom.js";
import { formatDateTime, formatDuration, percent } from "../format.js";
import { barChart } from "./charts.js";

const OUTCOME: Record<RunOutcome, { word: string; color: string }> = {
  running: { word: "running", color: "#2f6df6" },
  done: { word: "done", color: "#1a7f37" },
  stopped: { word: "stopped", color: "#c62828" },
  interrupted: { word: "interrupted", color: "#8a8f99" },
};

/** How many runs the charts show (the table shows every run fetched). */
const CHART_RUNS = 20;

/**
 * The run history page: a summary, two charts (coverage and duration of the latest runs, coloured by
 * outcome) and the table of runs (start, end, user, outcome, reason, coverage, duration, moves, bumps).
 */
export class HistoryView {
  private readonly body = byId("history-rows", HTMLTableSectionElement);
  private readonly summary = byId("history-summary", HTMLElement);
  private readonly charts = byId("history-charts", HTMLElement);
  private readonly message = byId("history-message", HTMLElement);
  private readonly refreshButton = byId("history-refresh", HTMLButtonElement);
  private readonly abort = new AbortController();
  private loading = false;

  constructor(
    private readonly api: ApiClient,
    private readonly onUnauthorized: () => void,
  ) {}

  bind(): void {
    this.refreshButton.addEventListener("click", () => void this.refresh(), { signal: this.abort.signal });
  }

  unbind(): void {
    this.abort.abort();
    this.body.replaceChildren();
    this.charts.replaceChildren();
    say(this.summary, null);
  }

  async refresh(): Promise<void> {
    if (this.loading) return;
    this.loading = true;
    try {
      const result = await this.api.history(100);
      if (!result.ok) {
        if (result.status === 401) return this.onUnauthorized();
        say(this.message, `The history cannot be read: ${result.error}`);
        return;
      }
      say(this.message, null);
      this.render(result.value.runs);
    } finally {
      this.loading = false;
    }
  }

  private render(runs: readonly RunRecord[]): void {
    this.body.replaceChildren(...runs.map((run) => this.row(run)));
    const counts = new Map<RunOutcome, number>();
    for (const r of runs) counts.set(r.outcome, (counts.get(r.outcome) ?? 0) + 1);
    const ended = runs.filter((r) => r.outcome !== "running");
    const mean = ended.length ? ended.reduce((sum, r) => sum + r.coverage, 0) / ended.length : null;
    say(
      this.summary,
      runs.length === 0
        ? "No run yet: press START on the dashboard."
        : `${runs.length} run${runs.length === 1 ? "" : "s"}: ` +
            [...counts].map(([o, n]) => `${n} ${OUTCOME[o].word}`).join(", ") +
            (mean === null ? "" : `; average coverage ${percent(mean)}`),
    );
    const latest = runs.slice(0, CHART_RUNS).reverse();
    if (latest.length === 0) return this.charts.replaceChildren();
    const longest = Math.max(...latest.map((r) => r.durationMs ?? 0), 1000);
    const tip = (r: RunRecord, what: string) =>
      `${formatDateTime(r.startedAt)} by ${r.user ?? "?"}: ${OUTCOME[r.outcome].word}, ${what}`;
    this.charts.replaceChildren(
      h(
        "figure",
        {},
        barChart(
          latest.map((r) => ({
            value: r.coverage,
            color: OUTCOME[r.outcome].color,
            title: tip(r, `${percent(r.coverage)} covered`),
          })),
          {
            label: `Coverage of the last ${latest.length} runs, oldest first: ${latest.map((r) => percent(r.coverage)).join(", ")}`,
            max: 1,
            top: "100%",
          },
        ),
        h("figcaption", {}, "Coverage per run"),
      ),
      h(
        "figure",
        {},
        barChart(
          latest.map((r) => ({
            value: r.durationMs ?? 0,
            color: OUTCOME[r.outcome].color,
            title: tip(r, r.durationMs === null ? "duration unknown" : formatDuration(r.durationMs)),
          })),
          {
            label: `Duration of the last ${latest.length} runs, oldest first, longest ${formatDuration(longest)}`,
            max: longest,
            top: formatDuration(longest),
          },
        ),
        h("figcaption", {}, "Duration per run"),
      ),
      h(
        "p",
        { class: "chart-key" },
        ...(["done", "stopped", "interrupted", "running"] as const).map((o) =>
          h("span", {}, h("span", { class: `swatch outcome-${o}`, "aria-hidden": "true" }), ` ${o} `),
        ),
      ),
    );
  }

  private row(run: RunRecord): HTMLTableRowElement {
    const why = run.message ?? run.reason ?? "";
    const tr = h(
      "tr",
      { "data-outcome": run.outcome, "data-run": run.id },
      h("td", {}, formatDateTime(run.startedAt)),
      h("td", {}, run.endedAt === null ? "—" : formatDateTime(run.endedAt)),
      h("td", {}, run.user ?? "—"),
      h("td", { class: `outcome outcome-text-${run.outcome}` }, OUTCOME[run.outcome].word),
      h("td", { class: "why" }, why || "—"),
      h("td", { class: "num" }, percent(run.coverage)),
      h("td", { class: "num" }, run.durationMs === null ? "—" : formatDuration(run.durationMs)),
      h("td", { class: "num" }, String(run.moves)),
      h("td", { class: "num" }, String(run.bumps)),
    );
    return tr;
  }
}
