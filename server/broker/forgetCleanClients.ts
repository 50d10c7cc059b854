import type { Aedes, Client } from "aedes";

/** The one method of aedes' persistence this touches (aedes-persistence: CallBackPersistence). */
interface OutgoingStore {
  outgoingClearMessageId(
    client: Client,
    packet: unknown,
    cb?: (err: Error | null, packet?: unknown) => void,
  ): unknown;
}

/**
 * aedes' memory persistence keeps an outgoing queue per client id and never drops one: a PUBACK from a
 * clean-session client (aedes sends retained messages on a wildcard filter at QoS 1) creates an empty queue
 * under its id for good. The console's browsers take a random id at every connection, so each page load
 * and reconnect left one behind. A clean session never has anything queued (aedes queues for persistent
 * sessions only), so its PUBACKs need not reach the store: nothing there to clear. An id that ever had a
 * persistent session (`hadPersistent`) still goes to the store, whose stale queue a clean connect drains.
 */
export function forgetCleanClients(aedes: Aedes, hadPersistent: (clientId: string) => boolean): void {
  const store = (aedes as unknown as { persistence: OutgoingStore }).persistence;
  const clear = store.outgoingClearMessageId.bind(store);
  store.outgoingClearMessageId = (client, packet, cb) => {
    if (!client.clean || hadPersistent(client.id)) return clear(client, packet, cb);
    if (!cb) return Promise.resolve(undefined);
    cb(null, undefined);
    return undefined;
  };
}
