/**
 * Resolve once `check` holds: for what arrives over real sockets or on another process's clock. It polls
 * on a timer (so sockets and other timers run in between, and a wait does not spin a shared CPU), never
 * sleeping a fixed time: every 2 ms at first, then less often the longer it waits, up to every 50 ms after a
 * second, so a check that is a request (GET /api/history while a run goes on) is not made thousands of times
 * on the CPU the run needs, while a short wait stays short. `timeoutMs` (real time) only bounds a broken
 * run, so it is generous: a busy machine that delivers late must not fail a correct one. `what` names the
 * wait in the error; a function can say how far it got.
 */
export async function eventually(
  check: () => boolean | Promise<boolean>,
  what: string | (() => string),
  timeoutMs = 20_000,
): Promise<void> {
  const began = performance.now();
  const deadline = began + timeoutMs;
  while (!(await check())) {
    const now = performance.now();
    if (now > deadline) throw new Error(`timed out waiting for ${typeof what === "string" ? what : what()}`);
    const pollMs = Math.min(50, 2 + (now - began) / 20);
    await new Promise((resolve) => setTimeout(resolve, pollMs));
  }
}
