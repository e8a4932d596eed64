// Turns foxglove.SceneUpdate messages into three.js objects.
//
// Each SceneEntity becomes one THREE.Group keyed by entity id. Robots are
// re-sent at 10-50 Hz, so an update reuses the objects of the previous
// version primitive by primitive (same kind, same index): meshes share unit
// geometries and per-colour materials and only get a new pose/scale; lines
// and triangle lists overwrite their buffers in place when the sizes match.
// Opaque cubes, spheres and cylinders are drawn instanced: the entity holds a
// bare Object3D "proxy" per primitive and one InstancedMesh per unit geometry
// draws all proxies, so 24 robots x (6 rods + contact spheres) cost a couple
// of draw calls instead of hundreds (which matters a lot under SwiftShader).

import * as THREE from 'three';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';

const EMISSIVE_FACTOR = 0.35;
const MAX_SHARED_MATERIALS = 2048;
const MIN_SCALE = 1e-6; // a zero scale makes the normal matrix singular
// Rods are 6 cm thick and the camera may be 40 m away: keep cylinders at
// least this many pixels wide so robots stay visible when zoomed out.
const MIN_CYLINDER_PX = 2.5;

const KINDS = ['arrows', 'cubes', 'spheres', 'cylinders', 'lines', 'triangles', 'texts'];

// Server colours are sRGB; vertex-colour buffers must hold linear values.
function srgbToLinear(c) {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}

function num(v, d = 0) {
  return typeof v === 'number' && Number.isFinite(v) ? v : d;
}

function applyPose(obj, pose) {
  const p = (pose && pose.position) || {};
  const o = (pose && pose.orientation) || {};
  obj.position.set(num(p.x), num(p.y), num(p.z));
  const qx = num(o.x), qy = num(o.y), qz = num(o.z), qw = num(o.w, 1);
  const n = Math.hypot(qx, qy, qz, qw);
  if (n > 1e-9) obj.quaternion.set(qx / n, qy / n, qz / n, qw / n);
  else obj.quaternion.identity();
}

function colorKey(c) {
  const q = (v) => Math.round(Math.min(1, Math.max(0, num(v, 1))) * 255);
  return ((q(c.r) * 256 + q(c.g)) * 256 + q(c.b)) * 256 + q(c.a);
}

export class SceneRenderer {
  constructor(scene) {
    this.root = new THREE.Group();
    this.root.name = 'scene-entities';
    scene.add(this.root);
    this.entities = new Map(); // id -> { group, prims: {kind: [Object3D]}, expiresAt, metadata }
    this.materials = new Map(); // colour key (+side) -> shared Lambert material
    this.lineObjects = new Set(); // LineSegments2 whose width follows the camera
    this.textObjects = new Set(); // scale-invariant sprites
    this.cylinderMeshes = new Set(); // widened when far away
    this.resolution = new THREE.Vector2(1280, 720);
    this.tmpColor = new THREE.Color();
    this.tmpVec = new THREE.Vector3();

    // Unit geometries, scaled per primitive.
    this.boxGeometry = new THREE.BoxGeometry(1, 1, 1);
    this.sphereGeometry = new THREE.SphereGeometry(0.5, 16, 10);
    this.cylinderGeometries = new Map(); // "bottom/top" -> geometry
    this.vertexColorMaterials = new Map(); // "opaque"/"transparent" -> material
    this.batches = new Map(); // unit geometry uuid -> { geometry, mesh, proxies }
    this.instanceMaterial = this._makeInstanceMaterial();
    this.tmpBox = new THREE.Box3();
  }

  // ---------------------------------------------------------------- public

  /** Applies one foxglove.SceneUpdate; returns true if it changed anything. */
  apply(update) {
    if (!update) return false;
    for (const d of update.deletions || []) {
      if (d.type === 1) {
        for (const id of [...this.entities.keys()]) this._remove(id);
      } else if (d.id !== undefined) {
        this._remove(d.id);
      }
    }
    const now = performance.now();
    for (const e of update.entities || []) this._upsert(e, now);
    return true;
  }

  /** Drops entities whose non-zero lifetime has run out. */
  expire(nowMs) {
    for (const [id, rec] of this.entities) {
      if (rec.expiresAt !== null && rec.expiresAt <= nowMs) this._remove(id);
    }
  }

  countWithPrefix(prefix) {
    let n = 0;
    for (const id of this.entities.keys()) if (id.startsWith(prefix)) n++;
    return n;
  }

  /** Groups of the entities whose id starts with prefix. */
  groupsWithPrefix(prefix) {
    const out = [];
    for (const [id, rec] of this.entities) if (id.startsWith(prefix)) out.push(rec.group);
    return out;
  }

  setResolution(w, h) {
    this.resolution.set(w, h);
  }

  /**
   * Per-frame work before rendering: camera-dependent sizes (world-unit line
   * widths become pixels with a 1 px floor so that 1 cm cables stay visible
   * from 30 m; thin cylinders get a minimum pixel width), then the instance
   * buffers are refilled from the proxies.
   */
  beforeRender(camera) {
    const pxPerUnitAt1m = this.resolution.y / (2 * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2));
    const camPos = camera.position;
    for (const line of this.lineObjects) {
      const mat = line.material;
      mat.resolution.copy(this.resolution);
      const u = line.userData;
      if (u.scaleInvariant) {
        mat.linewidth = Math.max(1, u.thickness);
      } else {
        const sphere = line.geometry.boundingSphere;
        let dist = 10;
        if (sphere) {
          this.tmpVec.copy(sphere.center).applyMatrix4(line.matrixWorld);
          dist = Math.max(0.1, this.tmpVec.distanceTo(camPos) - sphere.radius * 0.5);
        }
        mat.linewidth = Math.min(32, Math.max(1, (u.thickness * pxPerUnitAt1m) / dist));
      }
    }
    for (const m of this.cylinderMeshes) {
      const base = m.userData.baseSize;
      this.tmpVec.setFromMatrixPosition(m.matrixWorld);
      const dist = Math.max(0.1, this.tmpVec.distanceTo(camPos));
      const minD = (MIN_CYLINDER_PX * dist) / pxPerUnitAt1m;
      m.scale.x = Math.max(base.x, minD);
      m.scale.y = Math.max(base.y, minD);
    }
    const p5 = camera.projectionMatrix.elements[5];
    for (const s of this.textObjects) {
      const h = (2 * s.userData.fontPx) / (p5 * this.resolution.y);
      s.scale.set(h * s.userData.aspect, h, 1);
    }
    this.root.updateMatrixWorld(true);
    this._flushBatches();
  }

  /** World bounding box of an entity group (proxies included). */
  boxOf(group, target) {
    target.makeEmpty();
    const tmp = this.tmpBox;
    group.traverse((o) => {
      let geom = null;
      if (o.userData.batch) geom = o.userData.batch.geometry;
      else if ((o.isMesh || o.isLine) && !o.isSprite) geom = o.geometry;
      if (geom) {
        if (!geom.boundingBox) geom.computeBoundingBox();
        if (geom.boundingBox.isEmpty()) return;
        tmp.copy(geom.boundingBox).applyMatrix4(o.matrixWorld);
        target.union(tmp);
      } else if (o.isSprite) {
        tmp.min.setFromMatrixPosition(o.matrixWorld);
        target.expandByPoint(tmp.min);
      }
    });
    return target;
  }

  // --------------------------------------------------------------- entities

  _upsert(e, now) {
    const id = String(e.id ?? '');
    let rec = this.entities.get(id);
    if (!rec) {
      const group = new THREE.Group();
      group.name = id;
      this.root.add(group);
      rec = { group, prims: {}, expiresAt: null, metadata: [] };
      for (const k of KINDS) rec.prims[k] = [];
      this.entities.set(id, rec);
    }
    rec.metadata = e.metadata || [];
    rec.group.userData.metadata = rec.metadata;
    const life = e.lifetime || {};
    const lifeMs = num(life.sec) * 1e3 + num(life.nsec) / 1e6;
    rec.expiresAt = lifeMs > 0 ? now + lifeMs : null;

    this._sync(rec, 'cubes', e.cubes, (o, p) => this._updateCube(o, p));
    this._sync(rec, 'spheres', e.spheres, (o, p) => this._updateSphere(o, p));
    this._sync(rec, 'cylinders', e.cylinders, (o, p) => this._updateCylinder(o, p));
    this._sync(rec, 'arrows', e.arrows, (o, p) => this._updateArrow(o, p));
    this._sync(rec, 'lines', e.lines, (o, p) => this._updateLine(o, p));
    this._sync(rec, 'triangles', e.triangles, (o, p) => this._updateTriangles(o, p));
    this._sync(rec, 'texts', e.texts, (o, p) => this._updateText(o, p));
    if (e.models && e.models.length && !rec.warnedModels) {
      rec.warnedModels = true;
      console.warn('icosa viewer: model primitives are not supported (entity', id + ')');
    }
  }

  // Reuses the objects at the same index; update(null, prim) creates one.
  _sync(rec, kind, prims, update) {
    const list = rec.prims[kind];
    const n = Array.isArray(prims) ? prims.length : 0;
    for (let i = 0; i < n; i++) {
      const old = list[i] || null;
      const obj = update(old, prims[i] || {});
      if (obj !== old) {
        if (old) this._disposeObject(old, rec.group);
        list[i] = obj;
        rec.group.add(obj);
      }
    }
    while (list.length > n) this._disposeObject(list.pop(), rec.group);
  }

  _remove(id) {
    const rec = this.entities.get(String(id));
    if (!rec) return;
    for (const k of KINDS) for (const o of rec.prims[k]) this._disposeObject(o, rec.group);
    this.root.remove(rec.group);
    this.entities.delete(String(id));
  }

  // Shared unit geometries and shared materials are kept; owned ones freed.
  _disposeObject(obj, parent) {
    parent.remove(obj);
    this.lineObjects.delete(obj);
    this.textObjects.delete(obj);
    this.cylinderMeshes.delete(obj);
    obj.traverse((o) => {
      if (o.userData.batch) o.userData.batch.proxies.delete(o);
      if (o.userData.ownGeometry && o.geometry) o.geometry.dispose();
      if (o.userData.ownMaterial && o.material) {
        if (o.material.map) o.material.map.dispose();
        o.material.dispose();
      }
    });
  }

  // -------------------------------------------------------------- materials

  _linearColor(c, target) {
    c = c || {};
    return target.setRGB(num(c.r, 1), num(c.g, 1), num(c.b, 1), THREE.SRGBColorSpace);
  }

  _makeLambert(c, side) {
    const a = num(c && c.a, 1);
    const m = new THREE.MeshLambertMaterial({ side });
    this._linearColor(c, m.color);
    // Emissive keeps colours recognisable on the unlit side and in screenshots.
    m.emissive.copy(m.color).multiplyScalar(EMISSIVE_FACTOR);
    if (a < 1) {
      m.transparent = true;
      m.opacity = a;
      m.depthWrite = false;
    }
    return m;
  }

  /** Sets mesh.material to the shared material for colour c. */
  _setMeshColor(mesh, c, side = THREE.FrontSide) {
    c = c || { r: 1, g: 1, b: 1, a: 1 };
    const key = colorKey(c) * 4 + side;
    if (mesh.userData.colorKey === key) return;
    if (mesh.userData.ownMaterial) {
      mesh.material.dispose();
      mesh.userData.ownMaterial = false;
    }
    let m = this.materials.get(key);
    if (!m) {
      m = this._makeLambert(c, side);
      // Continuously varying colours would grow the cache without bound;
      // past the cap, materials belong to their mesh and die with it.
      if (this.materials.size < MAX_SHARED_MATERIALS) this.materials.set(key, m);
      else mesh.userData.ownMaterial = true;
    }
    mesh.material = m;
    mesh.userData.colorKey = key;
  }

  // -------------------------------------------------------------- instancing

  // White Lambert whose diffuse and emissive are both scaled by the
  // per-instance colour, matching _makeLambert's emissive = 0.35 x colour.
  _makeInstanceMaterial() {
    const m = new THREE.MeshLambertMaterial({ color: 0xffffff });
    m.emissive.setScalar(EMISSIVE_FACTOR);
    m.onBeforeCompile = (shader) => {
      shader.fragmentShader = shader.fragmentShader.replace(
        'vec3 totalEmissiveRadiance = emissive;',
        '#ifdef USE_COLOR\n vec3 totalEmissiveRadiance = emissive * vColor.rgb;\n#else\n vec3 totalEmissiveRadiance = emissive;\n#endif');
    };
    m.customProgramCacheKey = () => 'icosa-instance-emissive';
    return m;
  }

  _batch(geometry) {
    let b = this.batches.get(geometry.uuid);
    if (!b) {
      b = { geometry, mesh: null, proxies: new Set() };
      this._growBatch(b, 64);
      this.batches.set(geometry.uuid, b);
    }
    return b;
  }

  _growBatch(b, capacity) {
    if (b.mesh) {
      this.root.remove(b.mesh);
      b.mesh.dispose();
    }
    const mesh = new THREE.InstancedMesh(b.geometry, this.instanceMaterial, capacity);
    mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    mesh.setColorAt(0, new THREE.Color(1, 1, 1)); // creates instanceColor before the first compile
    mesh.instanceColor.setUsage(THREE.DynamicDrawUsage);
    mesh.count = 0;
    mesh.frustumCulled = false; // instances span the whole field
    mesh.name = 'instances';
    b.mesh = mesh;
    this.root.add(mesh);
  }

  _flushBatches() {
    for (const b of this.batches.values()) {
      const n = b.proxies.size;
      if (n > b.mesh.instanceMatrix.count) {
        let cap = b.mesh.instanceMatrix.count;
        while (cap < n) cap *= 2;
        this._growBatch(b, cap);
      }
      let i = 0;
      for (const proxy of b.proxies) {
        b.mesh.setMatrixAt(i, proxy.matrixWorld);
        b.mesh.setColorAt(i, proxy.userData.color);
        i++;
      }
      b.mesh.count = n;
      b.mesh.instanceMatrix.needsUpdate = true;
      b.mesh.instanceColor.needsUpdate = true;
    }
  }

  // ------------------------------------------------------------ primitives

  /**
   * A unit-geometry primitive: an instancing proxy when opaque, a plain mesh
   * with a shared material when translucent (instances cannot be sorted).
   */
  _unitPrim(obj, geometry, c) {
    c = c || { r: 1, g: 1, b: 1, a: 1 };
    if (num(c.a, 1) >= 0.999) {
      let proxy = obj && obj.userData.kind === 'instance' ? obj : null;
      if (!proxy) {
        proxy = new THREE.Object3D();
        proxy.userData.kind = 'instance';
        proxy.userData.color = new THREE.Color();
      }
      const batch = this._batch(geometry);
      if (proxy.userData.batch !== batch) {
        if (proxy.userData.batch) proxy.userData.batch.proxies.delete(proxy);
        batch.proxies.add(proxy);
        proxy.userData.batch = batch;
      }
      this._linearColor(c, proxy.userData.color);
      return proxy;
    }
    let mesh = obj && obj.isMesh && obj.userData.kind === 'unit' ? obj : null;
    if (!mesh) {
      mesh = new THREE.Mesh(geometry);
      mesh.userData.kind = 'unit';
    }
    if (mesh.geometry !== geometry) mesh.geometry = geometry;
    this._setMeshColor(mesh, c);
    return mesh;
  }

  _setScale(obj, size) {
    size = size || {};
    obj.scale.set(
      Math.max(MIN_SCALE, num(size.x, 1)),
      Math.max(MIN_SCALE, num(size.y, 1)),
      Math.max(MIN_SCALE, num(size.z, 1)));
  }

  _updateCube(obj, p) {
    const m = this._unitPrim(obj, this.boxGeometry, p.color);
    applyPose(m, p.pose);
    this._setScale(m, p.size);
    return m;
  }

  _updateSphere(obj, p) {
    const m = this._unitPrim(obj, this.sphereGeometry, p.color);
    applyPose(m, p.pose);
    this._setScale(m, p.size); // size holds diameters, the unit sphere has diameter 1
    return m;
  }

  /** Unit-length, unit-diameter (frustum) cylinder along +z, centred at 0. */
  _cylinderGeometry(bottom, top) {
    // Both 0 is what a serializer writes for unset fields: a plain cylinder.
    if (bottom === 0 && top === 0) bottom = top = 1;
    const key = bottom.toFixed(3) + '/' + top.toFixed(3);
    let g = this.cylinderGeometries.get(key);
    if (!g) {
      g = new THREE.CylinderGeometry(0.5 * top, 0.5 * bottom, 1, 16, 1, false);
      g.rotateX(Math.PI / 2); // three's cylinders run along +y; Foxglove's along +z
      this.cylinderGeometries.set(key, g);
    }
    return g;
  }

  _updateCylinder(obj, p) {
    const g = this._cylinderGeometry(num(p.bottom_scale, 1), num(p.top_scale, 1));
    const m = this._unitPrim(obj, g, p.color);
    applyPose(m, p.pose);
    this._setScale(m, p.size);
    m.userData.baseSize = { x: m.scale.x, y: m.scale.y };
    this.cylinderMeshes.add(m);
    return m;
  }

  // ArrowPrimitive points along local +x: a shaft cylinder then a cone head.
  _updateArrow(obj, p) {
    let g = obj;
    if (!g || g.userData.kind !== 'arrow') {
      g = new THREE.Group();
      g.userData.kind = 'arrow';
      const toX = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 1, 0), Math.PI / 2);
      const shaft = new THREE.Mesh(this._cylinderGeometry(1, 1));
      const head = new THREE.Mesh(this._cylinderGeometry(1, 1e-3));
      shaft.quaternion.copy(toX);
      head.quaternion.copy(toX);
      g.add(shaft, head);
    }
    const [shaft, head] = g.children;
    applyPose(g, p.pose);
    const sl = Math.max(MIN_SCALE, num(p.shaft_length, 1));
    const sd = Math.max(MIN_SCALE, num(p.shaft_diameter, 0.1));
    const hl = Math.max(MIN_SCALE, num(p.head_length, 0.3));
    const hd = Math.max(MIN_SCALE, num(p.head_diameter, 0.2));
    shaft.position.set(sl / 2, 0, 0);
    shaft.scale.set(sd, sd, sl);
    head.position.set(sl + hl / 2, 0, 0);
    head.scale.set(hd, hd, hl);
    this._setMeshColor(shaft, p.color);
    this._setMeshColor(head, p.color);
    return g;
  }

  // LinePrimitive -> fat line segments (WebGL ignores gl.lineWidth > 1).
  _updateLine(obj, p) {
    const pts = p.points || [];
    const cols = p.colors || [];
    const idx = p.indices && p.indices.length ? p.indices : null;
    const count = idx ? idx.length : pts.length;
    const type = num(p.type, 0);
    let nseg;
    if (type === 2) nseg = Math.floor(count / 2); // LINE_LIST
    else if (type === 1) nseg = count >= 3 ? count : Math.max(0, count - 1); // LINE_LOOP
    else nseg = Math.max(0, count - 1); // LINE_STRIP
    const perVertex = cols.length >= pts.length && pts.length > 0;

    let line = obj;
    if (!line || line.userData.kind !== 'line') {
      const mat = new LineMaterial({ linewidth: 1, worldUnits: false });
      line = new LineSegments2(new LineSegmentsGeometry(), mat);
      line.userData.kind = 'line';
      line.userData.ownGeometry = true;
      line.userData.ownMaterial = true;
      line.userData.nseg = -1;
      this.lineObjects.add(line);
    }
    applyPose(line, p.pose);
    line.userData.thickness = num(p.thickness, 0.02);
    line.userData.scaleInvariant = !!p.scale_invariant;

    const mat = line.material;
    if (mat.vertexColors !== perVertex) {
      mat.vertexColors = perVertex;
      mat.needsUpdate = true;
    }

    // Fill segment endpoints (and colours) straight into the typed arrays.
    let geom = line.geometry;
    const reuse = line.userData.nseg === nseg && nseg > 0 &&
      (!perVertex || geom.attributes.instanceColorStart);
    const pos = reuse ? geom.attributes.instanceStart.data.array : new Float32Array(nseg * 6);
    const col = perVertex
      ? (reuse ? geom.attributes.instanceColorStart.data.array : new Float32Array(nseg * 6))
      : null;
    let alphaSum = 0;
    let alphaN = 0;
    const at = (k) => (idx ? num(idx[k % count]) : k % count);
    const put = (slot, vi) => {
      const q = pts[vi] || {};
      pos[slot * 3] = num(q.x);
      pos[slot * 3 + 1] = num(q.y);
      pos[slot * 3 + 2] = num(q.z);
      if (col) {
        const c = cols[vi] || {};
        col[slot * 3] = srgbToLinear(num(c.r, 1));
        col[slot * 3 + 1] = srgbToLinear(num(c.g, 1));
        col[slot * 3 + 2] = srgbToLinear(num(c.b, 1));
        alphaSum += num(c.a, 1);
        alphaN++;
      }
    };
    for (let s = 0; s < nseg; s++) {
      const a = type === 2 ? 2 * s : s;
      put(2 * s, at(a));
      put(2 * s + 1, at(a + 1));
    }

    if (nseg === 0) {
      line.visible = false;
    } else {
      line.visible = true;
      if (reuse) {
        geom.attributes.instanceStart.data.needsUpdate = true;
        if (col) geom.attributes.instanceColorStart.data.needsUpdate = true;
        geom.computeBoundingBox();
        geom.computeBoundingSphere();
      } else {
        geom.dispose();
        geom = new LineSegmentsGeometry();
        geom.setPositions(pos);
        if (col) geom.setColors(col);
        line.geometry = geom;
      }
    }
    line.userData.nseg = nseg;

    // Without per-vertex colours the material colour carries the colour.
    let alpha;
    if (perVertex) {
      mat.color.setRGB(1, 1, 1);
      alpha = alphaN ? alphaSum / alphaN : 1;
    } else {
      this._linearColor(p.color, mat.color);
      alpha = num(p.color && p.color.a, 1);
    }
    const transparent = alpha < 0.999;
    if (mat.transparent !== transparent) {
      mat.transparent = transparent;
      mat.needsUpdate = true;
    }
    mat.opacity = alpha;
    return line;
  }

  _vertexColorMaterial(transparent) {
    const key = transparent ? 'transparent' : 'opaque';
    let m = this.vertexColorMaterials.get(key);
    if (!m) {
      m = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
      if (transparent) {
        m.transparent = true;
        m.opacity = 0.6;
        m.depthWrite = false;
      }
      this.vertexColorMaterials.set(key, m);
    }
    return m;
  }

  // TriangleListPrimitive: every 3 (indexed) points one triangle.
  _updateTriangles(obj, p) {
    const pts = p.points || [];
    const cols = p.colors || [];
    const idx = p.indices && p.indices.length ? p.indices : null;
    const n = pts.length;
    const perVertex = cols.length >= n && n > 0;

    let mesh = obj;
    if (!mesh || mesh.userData.kind !== 'triangles') {
      mesh = new THREE.Mesh(new THREE.BufferGeometry());
      mesh.userData.kind = 'triangles';
      mesh.userData.ownGeometry = true;
    }
    applyPose(mesh, p.pose);
    let geom = mesh.geometry;
    const posAttr = geom.getAttribute('position');
    const sameSize = posAttr && posAttr.count === n &&
      ((idx === null && !geom.index) || (idx && geom.index && geom.index.count === idx.length)) &&
      (!perVertex || geom.getAttribute('color'));
    if (!sameSize) {
      geom.dispose();
      geom = new THREE.BufferGeometry();
      geom.setAttribute('position', new THREE.BufferAttribute(new Float32Array(n * 3), 3));
      if (perVertex) geom.setAttribute('color', new THREE.BufferAttribute(new Float32Array(n * 3), 3));
      if (idx) geom.setIndex(new THREE.BufferAttribute(n > 65535 ? new Uint32Array(idx.length) : new Uint16Array(idx.length), 1));
      mesh.geometry = geom;
    }
    const pos = geom.getAttribute('position').array;
    for (let i = 0; i < n; i++) {
      const q = pts[i] || {};
      pos[3 * i] = num(q.x);
      pos[3 * i + 1] = num(q.y);
      pos[3 * i + 2] = num(q.z);
    }
    geom.getAttribute('position').needsUpdate = true;
    let transparent = false;
    if (perVertex) {
      const col = geom.getAttribute('color').array;
      for (let i = 0; i < n; i++) {
        const c = cols[i] || {};
        col[3 * i] = srgbToLinear(num(c.r, 1));
        col[3 * i + 1] = srgbToLinear(num(c.g, 1));
        col[3 * i + 2] = srgbToLinear(num(c.b, 1));
        if (num(c.a, 1) < 0.999) transparent = true;
      }
      geom.getAttribute('color').needsUpdate = true;
    }
    if (idx) {
      const ia = geom.index.array;
      for (let i = 0; i < idx.length; i++) ia[i] = Math.min(n - 1, Math.max(0, num(idx[i])));
      geom.index.needsUpdate = true;
    } else {
      geom.setDrawRange(0, n - (n % 3));
    }
    geom.computeVertexNormals();
    geom.computeBoundingBox();
    geom.computeBoundingSphere();

    // Terrain winding is not guaranteed, so triangles are double-sided.
    if (perVertex) {
      mesh.material = this._vertexColorMaterial(transparent);
      mesh.userData.colorKey = undefined;
    } else {
      this._setMeshColor(mesh, p.color, THREE.DoubleSide);
    }
    return mesh;
  }

  // TextPrimitive as a canvas-texture sprite. Always billboarded (a sprite
  // faces the camera); non-billboard text is drawn the same way.
  _updateText(obj, p) {
    const text = String(p.text ?? '');
    const c = p.color || { r: 1, g: 1, b: 1, a: 1 };
    const fontSize = Math.max(1e-3, num(p.font_size, 12));
    const scaleInvariant = !!p.scale_invariant;
    let sprite = obj;
    if (!sprite || sprite.userData.kind !== 'text') {
      const mat = new THREE.SpriteMaterial({ transparent: true, depthWrite: false });
      sprite = new THREE.Sprite(mat);
      sprite.userData.kind = 'text';
      sprite.userData.ownMaterial = true;
      sprite.renderOrder = 10;
    }
    const key = text + '|' + colorKey(c);
    if (sprite.userData.textKey !== key) {
      sprite.userData.textKey = key;
      const { texture, aspect } = this._textTexture(text, c);
      if (sprite.material.map) sprite.material.map.dispose();
      sprite.material.map = texture;
      sprite.material.needsUpdate = true;
      sprite.userData.aspect = aspect;
    }
    applyPose(sprite, p.pose);
    sprite.material.sizeAttenuation = !scaleInvariant;
    if (scaleInvariant) {
      sprite.userData.fontPx = fontSize;
      this.textObjects.add(sprite);
    } else {
      this.textObjects.delete(sprite);
      sprite.scale.set(fontSize * sprite.userData.aspect, fontSize, 1);
    }
    // Sit the label above its anchor rather than centred on it.
    sprite.center.set(0.5, 0);
    return sprite;
  }

  _textTexture(text, c) {
    const px = 48;
    const canvas = document.createElement('canvas');
    const ctx = canvas.getContext('2d');
    const font = `${px}px sans-serif`;
    ctx.font = font;
    const w = Math.max(1, Math.ceil(ctx.measureText(text).width) + 16);
    canvas.width = w;
    canvas.height = px + 16;
    ctx.font = font;
    ctx.textBaseline = 'middle';
    // A dark halo keeps light text readable over light terrain.
    ctx.lineWidth = 6;
    ctx.strokeStyle = 'rgba(10,14,20,0.8)';
    ctx.strokeText(text, 8, canvas.height / 2);
    const b = (v) => Math.round(255 * Math.min(1, Math.max(0, num(v, 1))));
    ctx.fillStyle = `rgba(${b(c.r)},${b(c.g)},${b(c.b)},${num(c.a, 1)})`;
    ctx.fillText(text, 8, canvas.height / 2);
    const texture = new THREE.CanvasTexture(canvas);
    texture.colorSpace = THREE.SRGBColorSpace;
    return { texture, aspect: canvas.width / canvas.height };
  }
}
