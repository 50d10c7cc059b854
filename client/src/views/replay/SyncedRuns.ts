/** One run's part of a side-by-side view at a shared instant. */
export interface RunAtInstant {
  /** the run's own play time (its START is 0): the shared instant, or its end once it has finished */
  t: number;
  finished: boolean;
  /** ms of play time at which it finished */
  finishedAt: number;
}

/**
 * Side by side, two (or more) runs share one playhead: each shows the same time since its own START, so
 * "who is ahead" is read across at a glance; a run that is over stays on its last instant and says when it
 * finished, while the other plays on. The shared axis is as long as the longest run. Pure.
 */
export class SyncedRuns {
  constructor(private readonly durations: readonly number[]) {}

  get duration(): number {
    return Math.max(0, ...this.durations);
  }

  at(shared: number): RunAtInstant[] {
    return this.durations.map((d) => ({
      t: Math.min(Math.max(0, shared), d),
      finished: shared >= d,
      finishedAt: d,
    }));
  }

  /** Which run finished first (index), or null when they finished at the same time. */
  firstToFinish(): number | null {
    if (this.durations.length < 2) return null;
    const best = Math.min(...this.durations);
    const winners = this.durations.flatMap((d, i) => (d === best ? [i] : []));
    return winners.length === 1 ? (winners[0] as number) : null;
  }
}
