/**
 * Whether a sonar reading or ctrl message is about robot `me`. Payloads carry an optional `robot`; one
 * without (a 2018 sonar in the room, an older cleaner) is the deployment's default robot's (ROBOT_ID), so
 * in a fleet the other robots, each in a room of its own, never act on a sensor that is not in their room.
 */
export function addressedTo(robot: string | undefined, me: string, ownsUnaddressed: boolean): boolean {
  return robot === undefined ? ownsUnaddressed : robot === me;
}
