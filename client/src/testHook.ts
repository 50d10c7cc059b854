import type { SimSnapshot } from "../../shared/state.js";

/**
 * TEST HOOK, read-only: `window.__ddr` lets the Playwright tests (tests/e2e) see what the 3D view draws
 * without parsing pixels.
 *   robot          where the robot mesh is drawn now, in scene tile units {x, y}
 *   lastSnapshot   the newest SimSnapshot received (or null)
 *   framesDrawn    frames rendered since the dashboard opened
 *   droppedMessages MQTT payloads dropped because they failed their schema
 * Every read returns fresh copies; nothing written to it reaches the app. It is installed while the
 * dashboard is open and removed at logout.
 */
export interface TestFigures {
  robot: { x: number; y: number };
  lastSnapshot: SimSnapshot | null;
  framesDrawn: number;
  droppedMessages: number;
}

declare global {
  interface Window {
    __ddr?: Readonly<TestFigures>;
  }
}

export function installTestHook(read: () => TestFigures): void {
  const hook = Object.freeze({
    get robot() {
      return { ...read().robot };
    },
    get lastSnapshot() {
      const s = read().lastSnapshot;
      return s === null ? null : structuredClone<SimSnapshot>(s);
    },
    get framesDrawn() {
      return read().framesDrawn;
    },
    get droppedMessages() {
      return read().droppedMessages;
    },
  });
  Object.defineProperty(window, "__ddr", {
    value: hook,
    configurable: true,
    enumerable: false,
    writable: false,
  });
}

export function removeTestHook(): void {
  delete window.__ddr;
}
