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
 * outcome), the replay tools (compare strategies on a room, two runs side by side, import a run file) and
 * the table of runs (start, end, user, outcome, reason, coverage, duration, moves, bumps; replay, download).
 */
export class HistoryView {
  private readonly body = byId("history-rows", HTMLTableSectionElement);
  private readonly summary = byId("history-summary", HTMLElement);
  private readonly charts = byId("history-charts", HTMLElement);
  private readonly message = byId("history-message", HTMLElement);
  private readonly refreshButton = byId("history-refresh", HTMLButtonElement);
  private readonly tools = byId("history-tools", HTMLElement);
  private readonly toolMessage = h("p", { id: "history-tool-message", role: "status", hidden: true });
  private readonly roomSelect = h("select", { id: "compare-room", "aria-label": "Room to compare in" });
  private readonly compareButton = h(
    "button",
    { type: "button", id: "compare-strategies" },
    "Compare strategies",
  );
  private readonly sideBySide = h(
    "button",
    { type: "button", id: "side-by-side", disabled: true },
    "Side by side",
  );
  private readonly importInput = h("input", {
    type: "file",
    id: "import-run",
    accept: "application/json,.json",
    class: "visually-hidden",
  });
  private readonly abort = new AbortController();
  /** runs picked for side by side, oldest pick first (at most two) */
  private picked: number[] = [];
  private loading = false;

  constructor(
    private readonly api: ApiClient,
    private readonly onUnauthorized: () => void,
    private readonly isAdmin = false,
    private readonly openReplay: (runIds: readonly number[]) => void = () => undefined,
  ) {}

  bind(): void {
    const { signal } = this.abort;
    this.refreshButton.addEventListener("click", () => void this.refresh(), { signal });
    this.compareButton.addEventListener("click", () => void this.compare(), { signal });
    this.sideBySide.addEventListener("click", () => this.openReplay(this.picked), { signal });
    this.importInput.addEventListener("change", () => void this.importFile(), { signal });
    this.tools.replaceChildren(
      h(
        "div",
        { class: "tool-row" },
        h("label", { for: "compare-room" }, "Room"),
        this.roomSelect,
        this.compareButton,
        h("span", { class: "hint" }, "seed (2018) against default, simulated, never the live robot"),
      ),
      h(
        "div",
        { class: "tool-row" },
        this.sideBySide,
        h("span", { class: "hint" }, "pick two runs of the same room in the table"),
        this.isAdmin ? this.importInput : null,
        this.isAdmin ? h("label", { for: "import-run", class: "button" }, "Import a run file…") : null,
      ),
      this.toolMessage,
    );
  }

  unbind(): void {
    this.abort.abort();
    this.body.replaceChildren();
    this.tools.replaceChildren();
    this.charts.replaceChildren();
    say(this.summary, null);
  }

  async refresh(): Promise<void> {
    if (this.loading) return;
    this.loading = true;
    try {
      if (this.roomSelect.options.length === 0) void this.loadRooms();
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
    const ends = {
      xFirst: formatDateTime(latest[0]?.startedAt ?? 0),
      xLast: latest.length > 1 ? formatDateTime(latest[latest.length - 1]?.startedAt ?? 0) : "",
    };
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
            yTitle: "coverage",
            ...ends,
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
            yTitle: "duration",
            ...ends,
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
      h("td", { class: "replay-cell" }, ...this.replayTools(run)),
    );
    return tr;
  }

  /** Replay, download and pick-for-side-by-side of a run with a recording. */
  private replayTools(run: RunRecord): Node[] {
    if (!run.recorded) return [document.createTextNode(run.outcome === "running" ? "…" : "—")];
    const replay = h("button", { type: "button", class: "replay-run" }, "Replay");
    replay.addEventListener("click", () => this.openReplay([run.id]));
    const download = h(
      "a",
      {
        href: `/api/history/${run.id}/recording`,
        download: `ddr-run-${run.id}.json`,
        class: "download-run",
        title: "Download the run file (to import elsewhere, or npm run replay)",
      },
      "Download",
    );
    const pick = h("input", {
      type: "checkbox",
      class: "pick-run",
      "aria-label": `Pick run ${run.id} for side by side`,
      checked: this.picked.includes(run.id),
    });
    pick.addEventListener("change", () => {
      this.picked = this.picked.filter((id) => id !== run.id);
      if (pick.checked) this.picked.push(run.id);
      // a third pick replaces the oldest
      if (this.picked.length > 2) {
        const dropped = this.picked.shift();
        const box = this.body.querySelector<HTMLInputElement>(`tr[data-run="${dropped}"] .pick-run`);
        if (box) box.checked = false;
      }
      this.sideBySide.disabled = this.picked.length !== 2;
    });
    const gap = () => document.createTextNode(" ");
    return [replay, gap(), download, gap(), pick];
  }

  private async loadRooms(): Promise<void> {
    const [rooms, state] = await Promise.all([this.api.rooms(), this.api.robotState()]);
    if (!rooms.ok) return say(this.toolMessage, `The rooms cannot be read: ${rooms.error}`);
    const current = state.ok ? state.value.room : null;
    this.roomSelect.replaceChildren(
      ...rooms.value.map((r) => h("option", { value: r.id, selected: r.id === current }, r.name)),
    );
  }

  /** Both strategies on the room now, simulated; the player opens on the two runs and waits for them. */
  private async compare(): Promise<void> {
    const room = this.roomSelect.value;
    if (!room) return say(this.toolMessage, "Choose a room to compare the strategies in.");
    this.compareButton.disabled = true;
    try {
      const result = await this.api.compare(room, ["seed", "default"]);
      if (!result.ok) {
        if (result.status === 401) return this.onUnauthorized();
        return say(this.toolMessage, `The comparison did not start: ${result.error}`);
      }
      say(this.toolMessage, null);
      this.openReplay(result.value.runIds);
    } finally {
      this.compareButton.disabled = false;
    }
  }

  /** An admin's import of a run file: it becomes a run of the history, to replay here. */
  private async importFile(): Promise<void> {
    const file = this.importInput.files?.[0];
    this.importInput.value = "";
    if (!file) return;
    let body: unknown;
    try {
      body = JSON.parse(await file.text());
    } catch {
      return say(this.toolMessage, `${file.name} is not a JSON file: nothing was imported.`);
    }
    const result = await this.api.importRecording(body);
    if (!result.ok) {
      if (result.status === 401) return this.onUnauthorized();
      return say(this.toolMessage, `${file.name} was not imported: ${result.error}`);
    }
    say(this.toolMessage, `${file.name} imported as run ${result.value.runId}.`);
    await this.refresh();
  }
}
