// Renders a .glb as a picture: three.js in headless Chromium (playwright-core), the real file
// loaded by three's GLTFLoader. For the README's preview and for looking at the results.
//
//   node scripts/render-glb.mjs FILE.glb OUT.png [--at X,Y] [--distance M] [--azimuth DEG]
//        [--elevation DEG] [--size WxH] [--top]
//
// X,Y are local metres (east, north) as in the file; without --at the camera frames the whole
// scene. --top looks straight down with north up (to check a texture's orientation).
// Needs: npm packages three and playwright-core (RENDER_MODULES names their node_modules, default
// ~/.cache/roadgen-render/node_modules), and Chromium (CHROMIUM, default /usr/bin/chromium).
import { createServer } from 'node:http';
import { readFileSync, existsSync } from 'node:fs';
import { join, resolve, extname } from 'node:path';
import { homedir } from 'node:os';

const args = process.argv.slice(2);
if (args.length < 2) {
  console.error('usage: render-glb.mjs FILE.glb OUT.png [--at X,Y] [--distance M] [--azimuth DEG] [--elevation DEG] [--size WxH] [--top]');
  process.exit(2);
}
const [glbPath, outPath] = args;
const opt = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
const modules = process.env.RENDER_MODULES || join(homedir(), '.cache/roadgen-render/node_modules');
const { chromium } = await import(join(modules, 'playwright-core/index.mjs'));
const [width, height] = opt('--size', '1600x1000').split('x').map(Number);
const view = {
  at: opt('--at', null)?.split(',').map(Number) ?? null,
  distance: Number(opt('--distance', '0')),
  azimuth: Number(opt('--azimuth', '200')),
  elevation: Number(opt('--elevation', '35')),
  top: args.includes('--top'),
  width,
  height,
};

const page = `<!doctype html><html><body style="margin:0">
<script type="importmap">{"imports":{"three":"/three/build/three.module.js","three/addons/":"/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
const view = ${JSON.stringify(view)};
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true, logarithmicDepthBuffer: true });
renderer.setSize(view.width, view.height);
renderer.outputColorSpace = THREE.SRGBColorSpace;
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xbfd4e6);
scene.add(new THREE.HemisphereLight(0xffffff, 0x808070, 1.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.3);
sun.position.set(-1, 2, -1);
scene.add(sun);
new GLTFLoader().load('/model.glb', (gltf) => {
  scene.add(gltf.scene);
  const box = new THREE.Box3().setFromObject(gltf.scene);
  const size = box.getSize(new THREE.Vector3());
  const centre = box.getCenter(new THREE.Vector3());
  let target = centre.clone();
  let distance = view.distance || Math.max(size.x, size.z) * 0.9;
  if (view.at) {
    // Local (east, north) to glTF (x, -z); the height of the ground there by a ray from above.
    const ray = new THREE.Raycaster(new THREE.Vector3(view.at[0], box.max.y + 10, -view.at[1]), new THREE.Vector3(0, -1, 0));
    const hit = ray.intersectObject(gltf.scene, true)[0];
    target = new THREE.Vector3(view.at[0], hit ? hit.point.y : centre.y, -view.at[1]);
  }
  const camera = new THREE.PerspectiveCamera(40, view.width / view.height, Math.max(distance / 2000, 0.1), distance * 20);
  if (view.top) {
    camera.position.set(target.x, target.y + distance, target.z);
    camera.up.set(0, 0, -1);
  } else {
    const az = view.azimuth * Math.PI / 180, el = view.elevation * Math.PI / 180;
    // Azimuth clockwise from north, the camera looking towards the target from there.
    camera.position.set(target.x + distance * Math.cos(el) * Math.sin(az), target.y + distance * Math.sin(el), target.z - distance * Math.cos(el) * Math.cos(az));
  }
  camera.lookAt(target);
  renderer.render(scene, camera);
  window.rendered = true;
}, undefined, (e) => { window.failed = String(e); });
</script></body></html>`;

const types = { '.js': 'text/javascript', '.glb': 'model/gltf-binary', '.html': 'text/html' };
const server = createServer((req, res) => {
  const url = decodeURIComponent(req.url.split('?')[0]);
  if (url === '/') {
    res.writeHead(200, { 'content-type': 'text/html' });
    return res.end(page);
  }
  const file = url === '/model.glb' ? resolve(glbPath) : join(modules, url);
  if (!existsSync(file)) {
    res.writeHead(404);
    return res.end();
  }
  res.writeHead(200, { 'content-type': types[extname(file)] || 'application/octet-stream' });
  res.end(readFileSync(file));
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
});
try {
  const tab = await browser.newPage({ viewport: { width, height } });
  tab.on('console', (m) => { if (m.type() === 'error') console.error('page:', m.text()); });
  await tab.goto(`http://127.0.0.1:${server.address().port}/`);
  await tab.waitForFunction(() => window.rendered || window.failed, null, { timeout: 600000, polling: 500 });
  const failed = await tab.evaluate(() => window.failed);
  if (failed) throw new Error(`loading ${glbPath}: ${failed}`);
  await tab.locator('canvas').screenshot({ path: outPath });
  console.log(`wrote ${outPath}`);
} finally {
  await browser.close();
  server.close();
}
