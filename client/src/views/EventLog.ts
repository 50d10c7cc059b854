import type { LogEntry } from "../../../shared/messages.js";
import { byId } from "../dom.js";
import { formatClockTime } from "../format.js";

const MAX_LINES = 100;

/**
 * The robot's event log, newest first ("bumped into table at (3,2)", "cleaning stopped: temperature 26.1 °C
 * above 25.0 °C"): the recent lines from the server at load, then the live ones from ddr/{robot}/log.
 */
export class EventLog {
  private readonly list = byId("event-log", HTMLOListElement);
  private readonly empty = byId("event-log-empty", HTMLElement);
  private readonly seen = new Set<string>();

  clear(): void {
    this.list.replaceChildren();
    this.seen.clear();
    this.empty.hidden = false;
  }

  /** Lines fetched from the server (oldest first); any already shown are skipped. */
  load(entries: readonly LogEntry[]): void {
    for (const entry of entries) this.add(entry);
  }

  add(entry: LogEntry): void {
    const key = `${entry.ts}|${entry.message}`;
    if (this.seen.has(key)) return;
    this.seen.add(key);
    const item = document.createElement("li");
    item.dataset.level = entry.level;
    const time = document.createElement("time");
    time.textContent = formatClockTime(entry.ts);
    item.append(time, ` ${entry.message}`);
    // Newest first; lines fetched after live ones arrived still land in time order.
    const after = [...this.list.children].find((li) => Number((li as HTMLElement).dataset.ts) < entry.ts);
    item.dataset.ts = String(entry.ts);
    this.list.insertBefore(item, after ?? null);
    while (this.list.children.length > MAX_LINES) this.list.lastElementChild?.remove();
    this.empty.hidden = true;
  }
}
