import type { BufferGeometry, Material, Object3D } from "three";

interface Drawable {
  geometry?: BufferGeometry;
  material?: Material | Material[];
}

/** Free the GPU buffers of every mesh and line under `root` (three.js does not garbage-collect them). */
export function disposeTree(root: Object3D): void {
  root.traverse((node) => {
    const drawable = node as Object3D & Drawable;
    drawable.geometry?.dispose();
    const material = drawable.material;
    if (material === undefined) return;
    for (const m of Array.isArray(material) ? material : [material]) m.dispose();
  });
}
