import type { Logger } from "../../shared/logger.js";
import type { Component } from "./Component.js";

/**
 * The components that run, in start order; stopped in reverse. Components can be added, replaced and
 * removed while the system runs (a robot's room switched, a recorder attached), each by its name.
 */
export class Composition {
  private readonly running: Component[] = [];

  constructor(private readonly log: Logger) {}

  /** the running components' names, in start order */
  names(): string[] {
    return this.running.map((c) => c.name);
  }

  /** the running component of that name and class (undefined: none, or not of that class) */
  get<T extends Component>(name: string, kind: abstract new (...args: never[]) => T): T | undefined {
    const found = this.running.find((c) => c.name === name);
    return found instanceof kind ? found : undefined;
  }

  /** Start `component` and keep it, last; a start that fails is stopped again and throws. */
  async add(component: Component): Promise<void> {
    this.checkFree(component.name);
    await this.startOrUndo(component);
    this.running.push(component);
  }

  /** Stop the component of `next`'s name and start `next` in its place (the same place in stop order). */
  async replace(next: Component): Promise<void> {
    const at = this.indexOf(next.name);
    await this.stopQuietly(this.running[at] as Component);
    this.running.splice(at, 1);
    await this.startOrUndo(next);
    this.running.splice(at, 0, next);
  }

  /** Stop the component of that name and drop it. */
  async remove(name: string): Promise<void> {
    const [gone] = this.running.splice(this.indexOf(name), 1);
    if (gone) await this.stopQuietly(gone);
  }

  /** Stop every component, the last started first; a failing stop is logged and the others still stop. */
  async stop(): Promise<void> {
    while (this.running.length > 0) await this.stopQuietly(this.running.pop() as Component);
  }

  private async startOrUndo(component: Component): Promise<void> {
    try {
      await component.start();
    } catch (err) {
      await this.stopQuietly(component);
      throw err;
    }
  }

  private async stopQuietly(component: Component): Promise<void> {
    try {
      await component.stop();
    } catch (err) {
      this.log.warn({ component: component.name, err: (err as Error).message }, "stop failed");
    }
  }

  private indexOf(name: string): number {
    const at = this.running.findIndex((c) => c.name === name);
    if (at < 0) throw new Error(`no component ${name} is running (running: ${this.names().join(", ")})`);
    return at;
  }

  private checkFree(name: string): void {
    if (this.running.some((c) => c.name === name)) throw new Error(`a component ${name} is already running`);
  }
}
