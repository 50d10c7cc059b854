/**
 * Whether a sonar reading or ctrl message heard on one of robot `me`'s topics is about `me`. Those topics are
 * `ddr/{me}/sensors|ctrl/…`, or the house-wide 2018 names when `me` is the default robot (shared/topics.ts
 * `roomSonar`, `robotCtrl`), so a payload naming no robot (a 2018 sonar in the room, an older cleaner) is
 * `me`'s, and one naming another robot is not: someone published on the house-wide names for a robot that
 * has topics of its own, and a sensor in the hall must not start or end a run in the kitchen.
 */
export function addressedTo(robot: string | undefined, me: string): boolean {
  return robot === undefined || robot === me;
}
