/**
 * What the cleaner needs from a robot, whatever its kind (Valetudo's capability idea): a component that
 * consumes `ddr/{robot}/move` and produces `ddr/{robot}/event` (and, for the virtual one, the room's sonar
 * readings). Virtual: a TCP client of the sim; physical: the robot speaks MQTT itself (docs/physical-robot.md).
 */
export interface RobotAdapter {
  start(): Promise<void>;
  stop(): Promise<void>;
  readonly connected: boolean;
}
