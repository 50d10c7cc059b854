import type { SimSnapshot } from "../../shared/state.js";
import type { RoomFigures } from "./room/RoomView.js";

/**
 * TEST HOOK, read-only: `window.__ddr` lets the Playwright tests (tests/e2e) see what the 3D view draws
 * without parsing pixels.
 *   robot          where the robot mesh is drawn now, in scene tile units {x, y}
 *   lastSnapshot   the newest SimSnapshot received (or null)
 *   framesDrawn    frames rendered since the dashboard opened
 *   drawing        a frame is scheduled (false: the 3D view is idle and draws nothing)
 *   camera         the 3D camera's position and target, world units (null without WebGL)
 *   droppedMessages MQTT payloads dropped because they failed their schema
 * Every read returns fresh copies; nothing written to it reaches the app. It is installed while the
 * dashboard is open and removed at logout.
 */
export interface TestFigures extends RoomFigures {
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
    get drawing() {
      return read().drawing;
    },
    get camera() {
      const c = read().camera;
      return c === null ? null : structuredClone(c);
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
