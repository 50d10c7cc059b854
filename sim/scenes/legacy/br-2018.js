// The students' 2018 scene ([BR] VirtualRobotJS/WebGLScene/sceneConfig.js), reconstructed from
// spec/virtual-robot-2018.md §1.6: a 25 × 25 floor delimited by four walls, one box in the middle.
// Static obstacles' y axis is flipped in 2018 (y = 1 is the top edge): wallUp is at y = 0.98.
// Loaded by sim/sceneLoader.ts without being run; converted to a 10 × 10 scene (sim/README.md, "2018 scenes").
const config = {
  floor: {
    size: { x: 25, y: 25 },
  },
  player: {
    position: { x: 0.14, y: 0.2 },
    speed: 0.2,
  },
  sonars: [
    {
      name: "sonar1",
      position: { x: 0.1, y: 0.05 },
      senseAxis: { x: false, y: true },
    },
    {
      name: "sonar2",
      position: { x: 0.95, y: 0.9 },
      senseAxis: { x: true, y: false },
    },
  ],
  movingObstacles: [],
  staticObstacles: [
    { name: "wallUp", centerPosition: { x: 0.58, y: 0.98 }, size: { x: 0.8, y: 0.01 } },
    { name: "wallDown", centerPosition: { x: 0.42, y: 0.02 }, size: { x: 0.8, y: 0.01 } },
    { name: "wallLeft", centerPosition: { x: 0.02, y: 0.42 }, size: { x: 0.01, y: 0.8 } },
    { name: "wallRight", centerPosition: { x: 0.98, y: 0.58 }, size: { x: 0.01, y: 0.8 } },
    { name: "middle", centerPosition: { x: 0.48, y: 0.46 }, size: { x: 0.1, y: 0.1 } },
  ],
};

export default config;
