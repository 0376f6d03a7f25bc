#include "modsynth/results/design_view.hpp"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "modsynth/results/design_svg.hpp"
#include "modsynth/results/three_js.hpp"
#include "modsynth/results/xml_text.hpp"

namespace modsynth::results {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxRows = 5000;            // longer trajectories are drawn at a stride
constexpr std::size_t kMaxMeshTriangles = 50000;  // larger meshes are drawn as their box

double round6(double x) { return std::round(x * 1e6) / 1e6; }

json vec(const Eigen::Vector3d& v) { return {round6(v.x()), round6(v.y()), round6(v.z())}; }

// Position and quaternion (x, y, z, w), as three.js composes them.
json pose(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {round6(T.translation().x()), round6(T.translation().y()), round6(T.translation().z()),
          q.x(), q.y(), q.z(), q.w()};
}

json robotJson(const urdf::UrdfModel& m) {
  json links = json::array(), joints = json::array();
  for (const auto& l : m.links) {
    json visuals = json::array();
    for (const auto& v : l.visuals) {
      json j = {{"name", v.name}, {"origin", pose(v.origin)}, {"rgba", {v.rgba[0], v.rgba[1], v.rgba[2], v.rgba[3]}}};
      switch (v.kind) {
        case urdf::UrdfVisual::Kind::Box: j["box"] = vec(v.size); break;
        case urdf::UrdfVisual::Kind::Cylinder: j["cylinder"] = {round6(v.radius), round6(v.length)}; break;
        case urdf::UrdfVisual::Kind::Sphere: j["sphere"] = round6(v.radius); break;
        case urdf::UrdfVisual::Kind::Other: continue;
      }
      visuals.push_back(j);
    }
    links.push_back({{"name", l.name}, {"visuals", visuals}});
  }
  for (const auto& j : m.joints)
    joints.push_back({{"name", j.name}, {"revolute", j.revolute}, {"origin", pose(j.origin)}, {"axis", vec(j.axis)}});
  return {{"links", links}, {"joints", joints}};
}

json obstaclesJson(const task::TaskSpec& task, const scene::Scene& scene) {
  json out = json::array();
  for (std::size_t i = 0; i < scene.shapes().size(); ++i) {
    const scene::ObstacleShape& o = scene.shapes()[i];
    switch (o.type) {
      case task::ObstacleType::Sphere: out.push_back({{"sphere", round6(o.radius)}, {"center", vec(o.center)}}); break;
      case task::ObstacleType::Box: {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = o.rotation;
        T.translation() = o.center;
        out.push_back({{"box", vec(2.0 * o.half)}, {"origin", pose(T)}});
        break;
      }
      case task::ObstacleType::Ground: out.push_back({{"ground", round6(o.z)}}); break;
      case task::ObstacleType::Halfspace:
        out.push_back({{"halfspace", vec(o.normal)}, {"center", vec(o.center)}});
        break;
      case task::ObstacleType::Cylinder:  // a scene holds a cylinder as a mesh
      case task::ObstacleType::Mesh: {
        const geometry::TriangleMesh& mesh = o.mesh->mesh();
        if (mesh.triangles.size() > kMaxMeshTriangles) {
          Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
          T.translation() = 0.5 * (mesh.lo + mesh.hi);
          out.push_back({{"box", vec(mesh.hi - mesh.lo)}, {"origin", pose(T)}, {"note", "mesh drawn as its bounding box"}});
          break;
        }
        json v = json::array(), t = json::array();
        for (const auto& p : mesh.vertices)
          for (int k = 0; k < 3; ++k) v.push_back(round6(p[k]));
        for (const auto& f : mesh.triangles)
          for (int k = 0; k < 3; ++k) t.push_back(f[k]);
        // The file's name only: the view carries no path of the machine it was made on.
        const task::Obstacle& source = task.obstacles[i];
        out.push_back({{"mesh", source.type == task::ObstacleType::Cylinder
                                    ? std::string("cylinder")
                                    : std::filesystem::path(source.file).filename().string()},
                       {"vertices", v}, {"triangles", t}});
        break;
      }
    }
  }
  return out;
}

// The page. @TITLE@, @DATA@ and @THREE@ are filled in; the script is plain ES2020.
constexpr const char* kPage = R"page(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>@TITLE@</title>
<meta name="viewport" content="width=device-width, initial-scale=1">
<style>
 html, body { margin: 0; height: 100%; font: 13px sans-serif; background: #fff; overflow: hidden; }
 #view { position: absolute; inset: 0; }
 #panel { position: absolute; left: 8px; top: 8px; background: rgba(255,255,255,0.85); padding: 6px 8px;
          border: 1px solid #ccc; border-radius: 4px; max-width: 40%; }
 #panel h1 { font-size: 14px; margin: 0 0 4px; }
 #controls { position: absolute; left: 8px; right: 8px; bottom: 8px; display: flex; gap: 8px; align-items: center;
             background: rgba(255,255,255,0.85); padding: 4px 8px; border: 1px solid #ccc; border-radius: 4px; }
 #controls input[type=range] { flex: 1; }
 .swatch { display: inline-block; width: 10px; height: 10px; border: 1px solid #000; margin-right: 4px; }
 #selftest { display: none; }
</style></head>
<body>
<div id="view"></div>
<div id="panel"><h1>@TITLE@</h1><div id="legend"></div>
 <div>grid: 0.1 m squares; axes at the origin: x red, y green, z blue (0.1 m); thin black lines: joint axes;
 dashed: the tool's path. Drag to turn, wheel to zoom.</div></div>
<div id="controls"><button id="play">pause</button><input id="time" type="range" min="0" max="1000" value="0">
 <span id="clock">0.00 s</span></div>
<pre id="selftest">pending</pre>
<script type="application/json" id="design-data">@DATA@</script>
<script type="text/plain" id="three-module">@THREE@</script>
<script type="module">
const selftest = location.hash === '#selftest';
const errors = [];
window.addEventListener('error', e => errors.push(String(e.message)));
const report = r => { document.getElementById('selftest').textContent = JSON.stringify(r); };
try {
  const source = document.getElementById('three-module').textContent;
  const THREE = await import(URL.createObjectURL(new Blob([source], { type: 'text/javascript' })));
  const data = JSON.parse(document.getElementById('design-data').textContent);
  await main(THREE, data);
} catch (e) {
  errors.push(String(e && e.stack || e));
  report({ errors });
  throw e;
}

async function main(THREE, data) {
  const pose = (o, a) => { o.position.set(a[0], a[1], a[2]); o.quaternion.set(a[3], a[4], a[5], a[6]); };
  const poseMatrix = a => new THREE.Matrix4().compose(new THREE.Vector3(a[0], a[1], a[2]),
      new THREE.Quaternion(a[3], a[4], a[5], a[6]), new THREE.Vector3(1, 1, 1));
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(1, -2, 3);
  scene.add(sun);

  // The robot: one group per URDF link, placed by the joints as URDF composes them.
  const links = data.robot.links.map(l => {
    const g = new THREE.Group();
    g.matrixAutoUpdate = false;
    for (const v of l.visuals) {
      let geo;
      if (v.box) geo = new THREE.BoxGeometry(v.box[0], v.box[1], v.box[2]);
      else if (v.cylinder) geo = new THREE.CylinderGeometry(v.cylinder[0], v.cylinder[0], v.cylinder[1], 24).rotateX(Math.PI / 2);
      else geo = new THREE.SphereGeometry(v.sphere, 24, 16);
      const mat = new THREE.MeshStandardMaterial({ color: new THREE.Color(v.rgba[0], v.rgba[1], v.rgba[2]),
                                                   roughness: 0.6, metalness: 0.1 });
      const mesh = new THREE.Mesh(geo, mat);
      mesh.name = v.name;
      pose(mesh, v.origin);
      g.add(mesh);
    }
    scene.add(g);
    return g;
  });
  const origins = data.robot.joints.map(j => poseMatrix(j.origin));
  data.robot.joints.forEach((j, i) => {  // each revolute axis, drawn in its child link's frame
    if (!j.revolute) return;
    const a = new THREE.Vector3(j.axis[0], j.axis[1], j.axis[2]).normalize().multiplyScalar(0.08);
    const geo = new THREE.BufferGeometry().setFromPoints([a.clone().negate(), a]);
    links[i + 1].add(new THREE.Line(geo, new THREE.LineBasicMaterial({ color: 0x000000 })));
  });
  const toolIndex = data.robot.links.findIndex(l => l.name === data.tool_link);
  const linkPoses = q => {  // the URDF's forward kinematics
    const world = [new THREE.Matrix4()];
    let qi = 0;
    data.robot.joints.forEach((j, i) => {
      const T = world[i].clone().multiply(origins[i]);
      if (j.revolute) T.multiply(new THREE.Matrix4().makeRotationAxis(
          new THREE.Vector3(j.axis[0], j.axis[1], j.axis[2]).normalize(), q[qi++]));
      world.push(T);
    });
    return world;
  };
  const toolAt = q => new THREE.Vector3().setFromMatrixPosition(linkPoses(q)[toolIndex]);

  // Targets, obstacles, the tool's path, the grid and the axes.
  const bounds = new THREE.Box3();
  const legend = document.getElementById('legend');
  data.targets.forEach(t => {
    const m = new THREE.Mesh(new THREE.SphereGeometry(0.012, 16, 12), new THREE.MeshStandardMaterial({ color: t.color }));
    m.position.set(...t.position);
    scene.add(m);
    bounds.expandByPoint(m.position);
    legend.insertAdjacentHTML('beforeend', `<div><span class="swatch" style="background:${t.color}"></span>target ${t.target}${t.reached ? '' : ' (not reached by this design)'}</div>`);
  });
  let groundZ = null;
  const obstacleMaterial = new THREE.MeshStandardMaterial({ color: 0x999999, transparent: true, opacity: 0.3, depthWrite: false, side: THREE.DoubleSide });
  for (const o of data.obstacles) {
    if (o.ground !== undefined) { groundZ = groundZ === null ? o.ground : Math.max(groundZ, o.ground); continue; }
    let m;
    if (o.sphere !== undefined) { m = new THREE.Mesh(new THREE.SphereGeometry(o.sphere, 32, 16), obstacleMaterial); m.position.set(...o.center); }
    else if (o.box) { m = new THREE.Mesh(new THREE.BoxGeometry(...o.box), obstacleMaterial); pose(m, o.origin); }
    else if (o.halfspace) {  // a square of its surface, 2 m wide
      m = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), obstacleMaterial);
      m.position.set(...o.center);
      m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), new THREE.Vector3(...o.halfspace));
    }
    else {
      const geo = new THREE.BufferGeometry();
      geo.setAttribute('position', new THREE.Float32BufferAttribute(o.vertices, 3));
      geo.setIndex(o.triangles);
      geo.computeVertexNormals();
      m = new THREE.Mesh(geo, obstacleMaterial);
    }
    scene.add(m);
  }
  const rows = data.rows;
  const path = rows.q.map(toolAt);
  path.forEach(p => bounds.expandByPoint(p));
  const pathLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints(path),
                                  new THREE.LineDashedMaterial({ color: 0x000000, dashSize: 0.01, gapSize: 0.008 }));
  pathLine.computeLineDistances();
  scene.add(pathLine);
  for (const r of data.target_rows) linkPoses(rows.q[r]).forEach(T => bounds.expandByPoint(new THREE.Vector3().setFromMatrixPosition(T)));
  bounds.expandByPoint(new THREE.Vector3(0, 0, 0));
  const size = bounds.getSize(new THREE.Vector3());
  const center = bounds.getCenter(new THREE.Vector3());
  const span = Math.max(size.x, size.y, size.z, 0.2);
  const cells = Math.max(4, Math.ceil(span * 1.4 / 0.1));
  const grid = new THREE.GridHelper(cells * 0.1, cells, 0x888888, 0xcccccc);
  grid.rotateX(Math.PI / 2);  // three.js grids lie in x-z; the task's ground is x-y
  grid.position.set(Math.round(center.x * 10) / 10, Math.round(center.y * 10) / 10, groundZ === null ? bounds.min.z : groundZ);
  scene.add(grid);
  scene.add(new THREE.AxesHelper(0.1));

  // Camera and a small orbit control (z up).
  const el = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: selftest });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  el.appendChild(renderer.domElement);
  const camera = new THREE.PerspectiveCamera(40, 1, span / 100, span * 50);
  camera.up.set(0, 0, 1);
  let azimuth = -Math.PI / 3, elevation = 0.45, distance = span * 2.4;
  const placeCamera = () => {
    camera.position.set(center.x + distance * Math.cos(elevation) * Math.cos(azimuth),
                        center.y + distance * Math.cos(elevation) * Math.sin(azimuth),
                        center.z + distance * Math.sin(elevation));
    camera.lookAt(center);
  };
  const resize = () => {
    const w = el.clientWidth || 800, h = el.clientHeight || 600;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  };
  window.addEventListener('resize', resize);
  resize();
  let drag = null;
  el.addEventListener('pointerdown', e => { drag = [e.clientX, e.clientY]; el.setPointerCapture(e.pointerId); });
  el.addEventListener('pointerup', () => { drag = null; });
  el.addEventListener('pointermove', e => {
    if (!drag) return;
    azimuth -= (e.clientX - drag[0]) * 0.01;
    elevation = Math.max(-1.5, Math.min(1.5, elevation + (e.clientY - drag[1]) * 0.01));
    drag = [e.clientX, e.clientY];
  });
  el.addEventListener('wheel', e => { distance *= Math.exp(e.deltaY * 0.001); e.preventDefault(); }, { passive: false });

  // The animation: the rows' own times, interpolated linearly between rows.
  const duration = rows.t[rows.t.length - 1];
  const qAt = t => {
    let hi = rows.t.findIndex(x => x >= t);
    if (hi <= 0) return rows.q[Math.max(hi, 0)];
    const lo = hi - 1, s = (t - rows.t[lo]) / (rows.t[hi] - rows.t[lo]);
    return rows.q[lo].map((x, k) => x + s * (rows.q[hi][k] - x));
  };
  const show = t => {
    linkPoses(qAt(t)).forEach((T, i) => { links[i].matrix.copy(T); links[i].matrixWorldNeedsUpdate = true; });
    document.getElementById('clock').textContent = `${t.toFixed(2)} s of ${duration.toFixed(2)} s`;
    document.getElementById('time').value = String(Math.round(1000 * t / Math.max(duration, 1e-9)));
  };
  let playing = !selftest, t = 0, last = null;
  document.getElementById('play').onclick = () => { playing = !playing; document.getElementById('play').textContent = playing ? 'pause' : 'play'; };
  document.getElementById('time').oninput = e => { playing = false; t = duration * Number(e.target.value) / 1000; document.getElementById('play').textContent = 'play'; };

  if (!selftest) {
    const frame = now => {
      if (playing && last !== null) t = (t + (now - last) / 1000) % Math.max(duration, 1e-9);
      last = now;
      show(t);
      placeCamera();
      renderer.render(scene, camera);
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
    return;
  }
  // Self-test: a fixed sequence of frames through the whole trajectory; what was drawn.
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const pixels = new Uint8Array(w * h * 4);
  const sample = () => {
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let drawn = 0, hash = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      if (pixels[i] < 250 || pixels[i + 1] < 250 || pixels[i + 2] < 250) drawn++;
      hash = (hash * 31 + pixels[i] + 7 * pixels[i + 1] + 13 * pixels[i + 2]) >>> 0;
    }
    return { drawn, hash };
  };
  const frames = [];
  const steps = 12;
  for (let k = 0; k < steps; ++k) {
    await new Promise(requestAnimationFrame);
    t = duration * k / (steps - 1);
    show(t);
    placeCamera();
    renderer.render(scene, camera);
    frames.push({ t, clock: document.getElementById('clock').textContent, ...sample() });
  }
  report({ errors, width: w, height: h, frames, links: links.length,
           visuals: links.reduce((n, g) => n + g.children.filter(c => c.isMesh).length, 0),
           duration, target_ids: data.target_ids, tool_at_targets: data.target_rows.map(r => toolAt(rows.q[r]).toArray()) });
}
</script>
</body></html>
)page";

void replaceAll(std::string& s, const std::string& key, const std::string& value) {
  for (std::size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size()))
    s.replace(at, key.size(), value);
}

// The template with its @KEY@ fields filled in one pass (a value is never scanned again,
// so a task name cannot place the data twice).
std::string fill(const std::string& page, const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string out;
  std::size_t at = 0;
  while (at < page.size()) {
    const std::size_t next = page.find('@', at);
    if (next == std::string::npos) break;
    out.append(page, at, next - at);
    const auto field = std::find_if(fields.begin(), fields.end(),
                                    [&](const auto& f) { return page.compare(next, f.first.size(), f.first) == 0; });
    if (field == fields.end()) {
      out += '@';
      at = next + 1;
    } else {
      out += field->second;
      at = next + field->first.size();
    }
  }
  out.append(page, std::min(at, page.size()), std::string::npos);
  return out;
}

}  // namespace

bool designViewAvailable() { return *threeJsModule() != '\0'; }

std::string designHtml(const task::TaskSpec& task, const scene::Scene& scene, const ViewInput& in) {
  if (!designViewAvailable()) return {};
  const TrajectoryRows& rows = *in.rows;
  // Rows at a stride when there are many, keeping every target's row.
  std::vector<int> keep;
  const std::size_t stride = (rows.q.size() + kMaxRows - 1) / kMaxRows;
  for (std::size_t i = 0; i < rows.q.size(); ++i)
    if (i % stride == 0 || i + 1 == rows.q.size() ||
        std::find(in.target_rows.begin(), in.target_rows.end(), static_cast<int>(i)) != in.target_rows.end())
      keep.push_back(static_cast<int>(i));
  json t = json::array(), q = json::array(), target_rows = json::array(), target_ids = in.targets;
  for (int i : keep) {
    t.push_back(rows.t[i]);
    json qi = json::array();
    for (int k = 0; k < rows.q[i].size(); ++k) qi.push_back(rows.q[i][k]);
    q.push_back(qi);
  }
  for (int r : in.target_rows)
    target_rows.push_back(std::lower_bound(keep.begin(), keep.end(), r) - keep.begin());
  json targets = json::array();
  for (std::size_t i = 0; i < task.targets.size(); ++i) {
    const bool reached = std::find(in.targets.begin(), in.targets.end(), static_cast<int>(i)) != in.targets.end();
    targets.push_back({{"target", i}, {"position", vec(task.targets[i].position)}, {"color", targetColour(static_cast<int>(i))},
                       {"reached", reached}});
  }
  const json data = {{"robot", robotJson(*in.robot)}, {"tool_link", in.tool_link}, {"rows", {{"t", t}, {"q", q}}},
                     {"target_rows", target_rows}, {"target_ids", target_ids}, {"targets", targets}, {"obstacles", obstaclesJson(task, scene)}};
  // Inside <script>, "</script" ends the element and "<!--" changes how it is read: no
  // '<', '>' or '&' is left as itself ("\u003c" is the same JSON string; outside strings
  // JSON has none of them).
  std::string data_text = data.dump(-1, ' ', false, json::error_handler_t::replace);
  replaceAll(data_text, "<", "\\u003c");
  replaceAll(data_text, ">", "\\u003e");
  replaceAll(data_text, "&", "\\u0026");
  return fill(kPage, {{"@TITLE@", xmlEscape(in.title)}, {"@DATA@", data_text}, {"@THREE@", threeJsModule()}});
}

}  // namespace modsynth::results
