/**
 * The MQTT rights Home Assistant's discovery adds on the embedded broker, for a discovery `prefix`:
 * - the console publishes the discovery configs and HA's state, and reads HA's commands and birth;
 * - Home Assistant's own account (HA_MQTT_USERNAME) publishes only the command topic, plus its birth and
 *   last will on `<prefix>/status` (HA sends them by default; aedes closes a connection whose publish it
 *   refuses, so refusing them would cut HA off), and reads only the discovery configs, HA's state and the
 *   cleaners' presence (availability). Anything else it publishes is refused, counted, and ends the
 *   connection; anything else it subscribes to is refused.
 */
export function haRights(prefix: string) {
  return {
    console: {
      publish: [`${prefix}/+/+/+/config`, "ddr/+/ha/state"],
      subscribe: [`${prefix}/+/+/+/config`, `${prefix}/status`, "ddr/+/ha/cmd"],
    },
    homeAssistant: {
      publish: ["ddr/+/ha/cmd", `${prefix}/status`],
      subscribe: [`${prefix}/#`, "ddr/+/ha/state", "ddr/+/presence/cleaner"],
    },
  };
}
