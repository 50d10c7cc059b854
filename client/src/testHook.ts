import type { SimSnapshot } from "../../shared/state.js";
import type { RoomFigures } from "./room/RoomView.js";
import type { ReplayFigures } from "./views/replay/ReplayPlayer.js";

/**
 * TEST HOOK, read-only: `window.__ddr` lets the Playwright tests (tests/e2e) see what the 3D view draws
 * without parsing pixels.
 *   robot          where the robot mesh is drawn now, in scene tile units {x, y}
 *   lastSnapshot   the newest SimSnapshot received (or null)
 *   framesDrawn    frames the dashboard's 3D view rendered since it opened (none while it is hidden)
 *   drawing        a frame is scheduled (false: the 3D view is idle and draws nothing)
 *   replay         the replay page: {framesDrawn, drawing} of its runs' 3D views, counted from its opening
 *   camera         the 3D camera's position and target, world units (null without WebGL)
 *   droppedMessages MQTT payloads dropped because they failed their schema
 * Every read returns fresh copies; nothing written to it reaches the app. It is installed while the
 * console is open (logged in) and removed at logout.
 */
export interface TestFigures extends RoomFigures {
  droppedMessages: number;
  replay: ReplayFigures;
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
    get replay() {
      return { ...read().replay };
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
