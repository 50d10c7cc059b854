/** What a key does to the camera while the 3D view has focus. */
export type CameraKeyAction =
  | { kind: "pan"; dx: number; dy: number }
  | { kind: "orbit"; left: number; up: number }
  | { kind: "zoom"; factor: number }
  | { kind: "reset" };

const PAN_PX = 24;
const ORBIT_RAD = Math.PI / 24;
const ZOOM = 1.2;

/**
 * The keyboard's way to do what a mouse or a finger does (WCAG 2.1.1): arrows pan, Shift+arrows orbit,
 * + and - zoom, 0 or Home goes back to the default view. Anything else is left to the page (null), so Tab
 * and the browser's own keys keep working.
 */
export function cameraKeyAction(key: string, shift: boolean): CameraKeyAction | null {
  const arrow = ARROWS[key];
  if (arrow) {
    const [x, y] = arrow;
    return shift
      ? { kind: "orbit", left: x * ORBIT_RAD, up: y * ORBIT_RAD }
      : { kind: "pan", dx: x * PAN_PX, dy: y * PAN_PX };
  }
  switch (key) {
    case "+":
    case "=":
      return { kind: "zoom", factor: ZOOM };
    case "-":
    case "_":
      return { kind: "zoom", factor: 1 / ZOOM };
    case "0":
    case "Home":
      return { kind: "reset" };
    default:
      return null;
  }
}

// [x, y] of the movement each arrow asks for; panning moves the room with the key, as dragging does.
const ARROWS: Partial<Record<string, [number, number]>> = {
  ArrowLeft: [1, 0],
  ArrowRight: [-1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};
