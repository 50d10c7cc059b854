import { AmbientLight, Color, DirectionalLight, HemisphereLight, type Scene } from "three";

/**
 * The room's light: sky and ground fill so no face is black, and one sun from the north-west so the boxes
 * read as boxes from above. The floor is unlit (FloorTiles), so these only shape the furniture and robot.
 */
export function lightRoom(world: Scene): void {
  world.background = new Color("#1d2330");
  world.add(new HemisphereLight("#ffffff", "#3a3f4a", 1.6), new AmbientLight("#ffffff", 0.4));
  const sun = new DirectionalLight("#ffffff", 1.6);
  sun.position.set(-4, 12, -6);
  world.add(sun);
}
