/**
 * Counts the work in flight between and inside the components of one process: MQTT publishes not yet routed
 * by the broker, deliveries not yet received, sim frames not yet read, work queued inside a component. The
 * product only counts; tests (and simulations) read `count()` to move virtual time only when nothing is on
 * its way, which makes a whole-system run reproducible on any machine, however loaded.
 */
export class InFlightCounter {
  /** publishes sent by the process's MQTT clients */
  published = 0;
  /** of those, the ones the broker has received */
  routed = 0;
  /** deliveries the broker made to the process's MQTT clients */
  delivered = 0;
  /** deliveries those clients have received */
  received = 0;
  /** frames written / read on the robot adapter's side of the sim link */
  adapterOut = 0;
  adapterIn = 0;
  /** frames read / written on the sim's side */
  simIn = 0;
  simOut = 0;
  private readonly probes: Array<() => number> = [];

  /** Register a component's own count of queued work (its event queue length, say); returns its removal. */
  addProbe(probe: () => number): () => void {
    this.probes.push(probe);
    return () => {
      const at = this.probes.indexOf(probe);
      if (at >= 0) this.probes.splice(at, 1);
    };
  }

  /** What is on its way right now: 0 when every message sent was received and no component has work queued. */
  count(): number {
    const mqtt = this.published - this.routed + (this.delivered - this.received);
    const tcp = this.adapterOut - this.simIn + (this.simOut - this.adapterIn);
    return mqtt + tcp + this.probes.reduce((sum, p) => sum + p(), 0);
  }

  /** Changes whenever anything moves: with count() at 0 and this unchanged, the process is quiet. */
  activity(): number {
    return this.published + this.received + this.adapterIn + this.simIn;
  }
}
