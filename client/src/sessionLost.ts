import type { ApiResult } from "./ApiClient.js";

/**
 * Whether an API answer says the session is gone (401: logged out elsewhere, expired, the user removed);
 * when it does, `onLost` has been told (the shell goes back to the login page) and the caller stops.
 */
export function sessionLost(result: ApiResult<unknown>, onLost: () => void): boolean {
  if (result.ok || result.status !== 401) return false;
  onLost();
  return true;
}
