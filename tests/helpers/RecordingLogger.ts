import type { Logger } from "../../shared/logger.js";

export interface LogLine {
  level: "debug" | "info" | "warn" | "error";
  msg: string;
  data: Record<string, unknown>;
}

/** A Logger that keeps what it is told, for tests that check the event log. */
export class RecordingLogger implements Logger {
  constructor(readonly lines: LogLine[] = []) {}

  debug(obj: object | string, msg?: string): void {
    this.add("debug", obj, msg);
  }
  info(obj: object | string, msg?: string): void {
    this.add("info", obj, msg);
  }
  warn(obj: object | string, msg?: string): void {
    this.add("warn", obj, msg);
  }
  error(obj: object | string, msg?: string): void {
    this.add("error", obj, msg);
  }
  child(): Logger {
    return new RecordingLogger(this.lines);
  }

  messages(level?: LogLine["level"]): string[] {
    return this.lines.filter((l) => !level || l.level === level).map((l) => l.msg);
  }

  private add(level: LogLine["level"], obj: object | string, msg?: string): void {
    if (typeof obj === "string") this.lines.push({ level, msg: obj, data: {} });
    else this.lines.push({ level, msg: msg ?? "", data: obj as Record<string, unknown> });
  }
}
