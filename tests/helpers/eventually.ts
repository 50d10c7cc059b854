/**
 * Resolve once `check` holds: for what arrives over real sockets or on another process's clock. It polls
 * every few ms (a timer, so sockets and other timers run in between, and a wait does not spin a shared
 * CPU), never sleeping a fixed time. `timeoutMs` (real time) only bounds a broken run, so it is generous:
 * a busy machine that delivers late must not fail a correct one. `what` names the wait in the error; a
 * function can say how far it got.
 */
export async function eventually(
  check: () => boolean | Promise<boolean>,
  what: string | (() => string),
  timeoutMs = 20_000,
): Promise<void> {
  const deadline = performance.now() + timeoutMs;
  while (!(await check())) {
    if (performance.now() > deadline)
      throw new Error(`timed out waiting for ${typeof what === "string" ? what : what()}`);
    await new Promise((resolve) => setTimeout(resolve, 2));
  }
}
