// What `cdpr view` pages use of three.js, bundled by build.mjs into one IIFE that defines
// the global THREE (src/view/three.min.js). Add a name here when viewer.js needs it; a
// unit test in src/commands/view/page.rs checks every THREE.* the viewer uses is listed.
export {
  AmbientLight, AxesHelper, Box3, BoxGeometry, BufferGeometry, CanvasTexture,
  CapsuleGeometry, Color, CylinderGeometry, DirectionalLight, EdgesGeometry,
  Float32BufferAttribute, Group, LineBasicMaterial, LineDashedMaterial, LineSegments,
  MathUtils, Matrix4, Mesh, MeshBasicMaterial, MeshStandardMaterial, PerspectiveCamera,
  Points, PointsMaterial, REVISION, SRGBColorSpace, Scene, SphereGeometry, Sprite,
  SpriteMaterial, Vector3, WebGLRenderer,
} from 'three';
export { OrbitControls } from 'three/addons/controls/OrbitControls.js';
export { ConvexGeometry } from 'three/addons/geometries/ConvexGeometry.js';
