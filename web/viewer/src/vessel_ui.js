// The 3D view and the result page of vesselcgal's web app, shared by the app (`vesselcgal serve`)
// and the self-contained HTML report (`vesselcgal report REPORT.json --html`).
// Bundled with three.js by `npm run build` into vesselcgal/web/static/vessel_ui.js (global VesselUI),
// so the page needs no network: everything it runs is in the package.
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const BACKGROUND = 0xf4f1ea;

const UP_VECTORS = {
  "+x": [1, 0, 0], "-x": [-1, 0, 0], "+y": [0, 1, 0], "-y": [0, -1, 0], "+z": [0, 0, 1], "-z": [0, 0, -1],
};

/**
 * Show a GLB mesh (bytes) in `container`: orbit with the mouse, wheel to zoom.
 * Vertex colours are kept (the parts of a scan, or the origin of each face of a result).
 * `up` is the mesh's up axis ("+z" by default), so the vessel stands upright on screen.
 * Returns {dispose()}.
 */
export function view(container, glbBytes, { up = "+z", clip = false } = {}) {
  // Measured before the old canvas goes: an empty view box is not displayed (and measures 0).
  const width = Math.max(container.clientWidth, 200);
  const height = Math.max(container.clientHeight, 200);
  container.replaceChildren();
  // preserveDrawingBuffer: the canvas can be read back (a screenshot, a test of what was drawn).
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  renderer.setClearColor(BACKGROUND);
  renderer.localClippingEnabled = true;
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x5a5040, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(35, width / height, 0.1, 1e6);
  camera.up.set(...(UP_VECTORS[up] || UP_VECTORS["+z"]));
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;

  let frame = 0;
  const render = () => {
    sun.position.copy(camera.position);
    renderer.render(scene, camera);
  };
  controls.addEventListener("change", render);

  const loaded = new Promise((resolve, reject) => {
    new GLTFLoader().parse(glbBytes, "", (gltf) => {
      const root = gltf.scene;
      // A cut through the axis shows the wall (the paper's cross-section), when asked.
      const upVec = new THREE.Vector3(...(UP_VECTORS[up] || UP_VECTORS["+z"]));
      root.traverse((obj) => {
        if (!obj.isMesh) return;
        const hasColours = !!obj.geometry.getAttribute("color");
        obj.material = new THREE.MeshStandardMaterial({
          color: hasColours ? 0xffffff : 0xc8b89a,
          vertexColors: hasColours,
          roughness: 0.8,
          metalness: 0.0,
          side: THREE.DoubleSide,
        });
        obj.geometry.computeVertexNormals();
      });
      scene.add(root);
      const box = new THREE.Box3().setFromObject(root);
      const centre = box.getCenter(new THREE.Vector3());
      const size = box.getSize(new THREE.Vector3()).length();
      // A view from the front, a little above, as a potter draws a vessel.
      const across = new THREE.Vector3(0, -1, 0);
      if (Math.abs(across.dot(upVec)) > 0.9) across.set(0, 0, -1);
      if (clip) {
        // Keep the half away from the eye, behind a plane through the centre that contains the up
        // axis and faces the eye: the cut wall is what one sees (the paper's cross-section).
        const normal = across.clone().negate();
        const plane = new THREE.Plane(normal, -normal.dot(centre));
        root.traverse((obj) => { if (obj.isMesh) obj.material.clippingPlanes = [plane]; });
      }
      const eye = across.multiplyScalar(1.5 * size).add(upVec.clone().multiplyScalar(1.0 * size));
      camera.position.copy(centre.clone().add(eye));
      camera.near = size / 1000;
      camera.far = size * 100;
      camera.updateProjectionMatrix();
      controls.target.copy(centre);
      controls.update();
      render();
      frame += 1;
      container.dataset.drawn = String(frame);
      resolve(box);
    }, reject);
  });
  const onResize = () => {
    const w = Math.max(container.clientWidth, 200), h = Math.max(container.clientHeight, 200);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    renderer.setSize(w, h);
    render();
  };
  window.addEventListener("resize", onResize);
  return {
    loaded,
    dispose() {
      window.removeEventListener("resize", onResize);
      controls.dispose();
      renderer.dispose();
    },
  };
}

/** A DOM element with attributes and children (text or nodes); shared with the page's own script. */
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

function fixed(x, digits) {
  return x === null || x === undefined || Number.isNaN(x) ? "n/a" : Number(x).toFixed(digits);
}

/** The numbers of a report as [label, value, test id] rows (what the page shows, and the tests read). */
export function resultNumbers(report) {
  const rows = [];
  const cap = report.capacity_ml;
  rows.push(["Capacity (brim-full)", cap === null || cap === undefined ? "n/a" : `${fixed(cap, 2)} ml`, "capacity"]);
  rows.push(["Material volume", `${fixed(report.material_volume_cm3, 3)} cm³`, "material"]);
  rows.push(["Target volume", `${fixed(report.target_volume_cm3, 3)} cm³`, "target"]);
  rows.push(["Relative error δ", Number(report.relative_error).toExponential(1), "delta"]);
  rows.push(["Wall offset k", `${fixed(report.k_mm, 3)} mm`, "k"]);
  const wall = (report.geometry || {}).wall_thickness_mm;
  if (wall) rows.push(["Wall thickness min / median / max",
    `${fixed(wall.min, 2)} / ${fixed(wall.median, 2)} / ${fixed(wall.max, 2)} mm`, "wall"]);
  const model = report.thickness_model;
  if (model) rows.push(["Thickness model", model.model, "thickness-model"]);
  rows.push(["Converged, valid", `${report.converged ? "yes" : "no"}, ${report.valid ? "yes" : "no"}`, "ok"]);
  rows.push(["Engine, resolution", `${report.engine}, r = ${report.resolution}`, "engine"]);
  rows.push(["Time", `${fixed(report.total_s, 1)} s`, "time"]);
  return rows;
}

/** The iterations so far as a table (k, V(k), δ per full build). */
export function iterationTable(iterations) {
  const table = el("table", { class: "iterations", "data-testid": "iterations" },
    el("tr", {}, el("th", {}, "#"), el("th", {}, "k (mm)"), el("th", {}, "V(k) (cm³)"), el("th", {}, "δ")));
  iterations.forEach((it, i) => {
    table.append(el("tr", {}, el("td", {}, i + 1), el("td", {}, fixed(it.k_mm, 4)),
      el("td", {}, fixed(it.volume_cm3, 3)), el("td", {}, Number(it.delta).toExponential(2))));
  });
  return table;
}

const FIGURES = [
  ["cross_section.png", "Cross-section"],
  ["filling_curve.png", "Filling curve"],
  ["thickness_profile.png", "Wall thickness"],
  ["convergence.png", "Convergence"],
];

/**
 * Draw a finished run into `container`: the numbers, the levels, the 3D view, the figures, the downloads.
 * `source.url(name)` gives the address (or data: URL) of a file of the run, `source.mesh()` a promise of
 * the coloured result as GLB bytes, `source.files` the names to offer, `source.bundle` a zip's address.
 */
export function renderResult(container, report, source) {
  container.replaceChildren();
  const numbers = el("table", { class: "numbers", "data-testid": "numbers" });
  for (const [label, value, id] of resultNumbers(report)) {
    numbers.append(el("tr", {}, el("th", {}, label), el("td", { "data-testid": `value-${id}` }, value)));
  }
  const cap = report.capacity || {};
  const levels = el("table", { class: "levels", "data-testid": "levels" },
    el("tr", {}, el("th", {}, "Filled to"), el("th", {}, "Height (mm)"), el("th", {}, "Volume (ml)")));
  for (const lv of cap.levels || []) {
    levels.append(el("tr", {}, el("td", {}, `${Math.round(lv.fraction * 100)} % of the inner height`),
      el("td", {}, fixed(lv.height_mm, 1)), el("td", {}, fixed(lv.ml, 2))));
  }
  const viewBox = el("div", { class: "view3d", "data-testid": "result-view" });
  const legend = el("p", { class: "legend" },
    el("span", { class: "swatch red" }), " reconstructed inner surface ",
    el("span", { class: "swatch yellow" }), " outer shell S ",
    el("span", { class: "swatch blue" }), " scanned inside I");
  const clipLabel = el("label", {}, el("input", { type: "checkbox", "data-testid": "clip" }), " cut open");
  const figures = el("div", { class: "figures" });
  for (const [name, title] of FIGURES) {
    if (!source.files.includes(name)) continue;
    figures.append(el("figure", {}, el("img", { src: source.url(name), alt: title, "data-testid": `figure-${name}` }),
      el("figcaption", {}, title)));
  }
  const downloads = el("ul", { class: "downloads", "data-testid": "downloads" });
  for (const name of source.files) {
    downloads.append(el("li", {}, el("a", { href: source.url(name), download: name }, name)));
  }
  if (source.bundle) downloads.append(el("li", {}, el("a", { href: source.bundle, download: "bundle.zip" }, "everything (zip)")));
  const warnings = el("ul", { class: "warnings" });
  for (const w of report.warnings || []) warnings.append(el("li", {}, w));
  for (const w of report.cleaning || []) warnings.append(el("li", {}, `repaired: ${w}`));

  container.append(
    el("div", { class: "result-grid" },
      el("section", {}, el("h3", {}, "Numbers"), numbers, el("h3", {}, "Levels"), levels, warnings),
      el("section", {}, el("h3", {}, "Result in 3D"), viewBox, legend, clipLabel)),
    el("h3", {}, "Iterations"), iterationTable(report.iterations || []),
    el("h3", {}, "Figures"), figures,
    el("h3", {}, "Downloads"), downloads);

  let shown = null;
  const draw = (clip) => source.mesh().then((bytes) => {
    if (shown) shown.dispose();
    shown = view(viewBox, bytes, { up: report.up || "+z", clip });
    return shown.loaded;
  });
  clipLabel.querySelector("input").addEventListener("change", (ev) => draw(ev.target.checked));
  return draw(false);
}

/** Bytes of a base64 string (the mesh embedded in the self-contained report). */
export function base64Bytes(text) {
  const bin = atob(text);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out.buffer;
}
