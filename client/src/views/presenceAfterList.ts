import type { RobotPresence } from "../../../shared/messages.js";

/**
 * A robot's presence once the console's list of robots (GET /api/robots) has answered: the list's, except
 * for the components the live link has spoken of meanwhile (`heard`). The list is asked once, as the page
 * opens, and may have left the server before a change the live link has already brought (a cleaner's last
 * will): the live word is the newer, and the live link brings every later change too.
 */
export function presenceAfterList(listed: RobotPresence, heard: RobotPresence | undefined): RobotPresence {
  return { ...listed, ...heard };
}
