// The sceneConfig.js example of spec/virtual-robot-2018.md §1.5 (the format of ConfigurableThreejsApp's
// WebGLScene/sceneConfig.js): a 40 × 40 floor, one sonar, one ball rolling along x, one thin wall.
// Loaded by sim/sceneLoader.ts without being run; converted to a 16 × 16 scene (sim/README.md, "2018 scenes").
const config = {
  floor: {
    size: { x: 40, y: 40 }, // world units
  },
  player: {
    position: { x: 0.5, y: 0.8 }, // relative 0..1, (0,0) top-left
    speed: 0.2,
  },
  sonars: [
    {
      name: "sonar-1",
      position: { x: 0.8, y: 0.8 },
      senseAxis: { x: true, y: false },
    },
  ],
  movingObstacles: [
    {
      name: "moving-obstacle-1",
      position: { x: 0.5, y: 0.4 },
      directionAxis: { x: true, y: false },
      speed: 1,
      range: 4,
    },
  ],
  staticObstacles: [
    {
      name: "static-obstacle-1",
      centerPosition: { x: 0.2, y: 0.5 }, // y flipped: y = 1 is the top edge
      size: { x: 0.4, y: 0.01 },
    },
  ],
};

export default config;
