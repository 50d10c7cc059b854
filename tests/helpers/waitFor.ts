/**
 * Wait until `check` holds, turning the event loop (never a fixed sleep): for messages that travel over
 * real sockets and arrive a few turns later. Fails with `what` after `maxTurns` turns.
 */
export async function waitFor(check: () => boolean, what: string, maxTurns = 20_000): Promise<void> {
  for (let i = 0; i < maxTurns; i++) {
    if (check()) return;
    await new Promise<void>((resolve) => setImmediate(resolve));
  }
  throw new Error(`timed out waiting for ${what}`);
}
