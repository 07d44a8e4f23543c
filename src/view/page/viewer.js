// hexcmap view: the page's viewer.  Reads the meshes from the JSON in
// #hexcmap-data (written by src/view/page.cpp: base64 buffers of points
// quantized to 16 bits in a frame shared by the meshes, hexes, faces with
// the hexes on both sides, per-hex component / block / scaled Jacobian,
// block sizes, singular curves and B-edges as vertex chains) and draws, with
// three.js, for each mesh:
//  - the faces between kept and peeled hexes (at first: the boundary),
//    coloured by component, block or scaled Jacobian, lit by a head light;
//  - the singular curves as tubes in their valence / kind colour (unlit);
//  - the B-edges as thin dark lines.
// Two meshes share one camera (one canvas, two viewports).
// URL hash options (for links and the browser test): az, el (degrees),
// layout (both|0|1), colour (component|block|sj), axis (x|y|z), peel (0..1),
// flip (1), curves (0|1), front (0|1), bedges (0|1), flat (1: unlit and not
// antialiased, every pixel of a face exactly its colour).
(function () {
  'use strict';
  var t0 = performance.now();
  var report = window.hexcmapError || function (m) { throw new Error(m); };

  var BACKGROUND = 0xf4f4f4, BEDGE = 0x262626;
  var HIGHLIGHT = [1, 1, 1];

  function hashOptions() {
    var o = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      if (!kv) return;
      var i = kv.indexOf('=');
      o[decodeURIComponent(i < 0 ? kv : kv.slice(0, i))] = i < 0 ? '1' : decodeURIComponent(kv.slice(i + 1));
    });
    return o;
  }

  function decode(buffer) {
    var bin = atob(buffer.data), n = bin.length, bytes = new Uint8Array(n);
    for (var i = 0; i < n; ++i) bytes[i] = bin.charCodeAt(i);
    if (buffer.type === 'u8') return bytes;
    if (buffer.type === 'u16') return new Uint16Array(bytes.buffer);
    return new Uint32Array(bytes.buffer);
  }

  function rgb(hex) {
    var v = parseInt(hex.slice(1), 16);
    return [(v >> 16 & 255) / 255, (v >> 8 & 255) / 255, (v & 255) / 255];
  }

  // Faces of a hex in core/hex_mesh.h's order, outward for a positive hex.
  var HEX_FACES = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [0, 4, 7, 3], [1, 2, 6, 5]];

  function sjColour(s) {  // red (<= 0) -> yellow (0.5) -> green-blue (1)
    var t = Math.max(0, Math.min(1, s));
    if (t < 0.5) return [0.85, 0.15 + 1.3 * t, 0.15];
    return [0.85 - 1.4 * (t - 0.5), 0.8 - 0.1 * (t - 0.5), 0.15 + 1.1 * (t - 0.5)];
  }

  function blockColour(b) {
    var h = (b * 0.6180339887) % 1, s = 0.55, v = 0.95;
    var i = Math.floor(h * 6), f = h * 6 - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    return [[v, t, p], [q, v, p], [p, v, t], [p, q, v], [t, p, v], [v, p, q]][i % 6];
  }

  // ---- one mesh ------------------------------------------------------------

  // An indexed triangle geometry: attributes maps a name to 3 floats per vertex.
  function triangles(attributes, index) {
    var g = new THREE.BufferGeometry();
    for (var name in attributes) g.setAttribute(name, new THREE.BufferAttribute(attributes[name], 3));
    g.setIndex(new THREE.BufferAttribute(index, 1));
    g.computeBoundingSphere();
    return g;
  }

  function Mesh(data, frame) {
    var b = data.buffers, i, k;
    this.data = data;
    this.name = data.name;
    var q = decode(b.points), np = data.points;
    this.points = new Float32Array(3 * np);
    for (i = 0; i < np; ++i)
      for (k = 0; k < 3; ++k) this.points[3 * i + k] = (q[3 * i + k] / 65535 - 0.5) * frame.extent[k];
    this.hexes = decode(b.hexes);
    this.nh = data.hexes;
    this.faceHex = decode(b.face_hex);
    this.faceLocal = decode(b.face_local);
    this.faceOther = decode(b.face_other);
    this.component = decode(b.component);
    this.block = decode(b.block);
    this.blockSize = decode(b.block_size);
    this.blockComponent = decode(b.block_component);
    var sjq = decode(b.sj);
    this.sj = new Float32Array(this.nh);
    for (i = 0; i < this.nh; ++i) this.sj[i] = sjq[i] / 65535 * 2 - 1;
    this.palette = data.palette.map(rgb);
    this.blockHexes = new Uint32Array(data.blocks);
    for (i = 0; i < this.nh; ++i) this.blockHexes[this.block[i]]++;
    // hex centres, for peeling
    this.centre = new Float32Array(3 * this.nh);
    for (i = 0; i < this.nh; ++i)
      for (var c = 0; c < 8; ++c) {
        var v = this.hexes[8 * i + c];
        for (k = 0; k < 3; ++k) this.centre[3 * i + k] += this.points[3 * v + k] / 8;
      }
    this.curveVertices = decode(b.curve_vertices);
    this.curveOffsets = decode(b.curve_offsets);
    this.bedgeVertices = decode(b.bedge_vertices);
    this.bedgeOffsets = decode(b.bedge_offsets);
    // mean length of the B-edges' mesh edges: the curves' scale
    var sum = 0, count = 0;
    for (i = 0; i + 1 < this.bedgeOffsets.length; ++i)
      for (var e = this.bedgeOffsets[i]; e + 1 < this.bedgeOffsets[i + 1]; ++e) {
        sum += this.distance(this.bedgeVertices[e], this.bedgeVertices[e + 1]);
        ++count;
      }
    this.edgeLength = count ? sum / count : 1;
    this.scene = new THREE.Scene();
    this.surface = null;
    this.tubes = null;
    this.bedges = null;
    this.quadHex = null;
  }

  // Puts `object` into the scene as this[key], in place of (and disposing) the one it replaces.
  Mesh.prototype.replace = function (key, object) {
    if (this[key]) {
      this.scene.remove(this[key]);
      this[key].geometry.dispose();
    }
    this[key] = object;
    this.scene.add(object);
  };

  Mesh.prototype.distance = function (a, b) {
    var p = this.points, dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
    return Math.sqrt(dx * dx + dy * dy + dz * dz);
  };

  Mesh.prototype.hexColour = function (h, mode) {
    if (mode === 'block') return blockColour(this.block[h]);
    if (mode === 'sj') return sjColour(this.sj[h]);
    return this.palette[this.component[h]];
  };

  /// The faces between kept and peeled hexes (and kept boundary faces),
  /// each as its own 4 vertices: flat colour and normal per quad.
  Mesh.prototype.buildSurface = function (state, material) {
    var nf = this.faceHex.length, keep = new Uint8Array(this.nh), h, f;
    var axis = state.axis, t = state.peelAt, flip = state.flip, all = state.peel >= 1 && !flip;
    for (h = 0; h < this.nh; ++h) {
      var c = this.centre[3 * h + axis];
      keep[h] = all ? 1 : flip ? (c > t ? 1 : 0) : (c <= t ? 1 : 0);
    }
    var shown = [];
    for (f = 0; f < nf; ++f) {
      var a = this.faceHex[f], o = this.faceOther[f], ka = keep[a], kb = o > 0 ? keep[o - 1] : 0;
      if (ka && !kb) shown.push(f, 0);
      else if (!ka && kb) shown.push(f, 1);
    }
    var nq = shown.length / 2;
    var pos = new Float32Array(12 * nq), nor = new Float32Array(12 * nq), col = new Float32Array(12 * nq);
    var index = nq * 4 > 65535 ? new Uint32Array(6 * nq) : new Uint16Array(6 * nq);
    this.quadHex = new Uint32Array(nq);
    var P = this.points, ids = [0, 0, 0, 0];
    for (var s = 0; s < nq; ++s) {
      f = shown[2 * s];
      var reversed = shown[2 * s + 1] === 1;
      h = reversed ? this.faceOther[f] - 1 : this.faceHex[f];
      this.quadHex[s] = h;
      var local = HEX_FACES[this.faceLocal[f]], base = 8 * this.faceHex[f];
      for (var i = 0; i < 4; ++i) ids[i] = this.hexes[base + local[reversed ? 3 - i : i]];
      // normal: cross product of the diagonals
      var d1x = P[3 * ids[2]] - P[3 * ids[0]], d1y = P[3 * ids[2] + 1] - P[3 * ids[0] + 1], d1z = P[3 * ids[2] + 2] - P[3 * ids[0] + 2];
      var d2x = P[3 * ids[3]] - P[3 * ids[1]], d2y = P[3 * ids[3] + 1] - P[3 * ids[1] + 1], d2z = P[3 * ids[3] + 2] - P[3 * ids[1] + 2];
      var nx = d1y * d2z - d1z * d2y, ny = d1z * d2x - d1x * d2z, nz = d1x * d2y - d1y * d2x;
      var len = Math.sqrt(nx * nx + ny * ny + nz * nz) || 1;
      var colour = this.hexColour(h, state.colourBy);
      if (state.marked && state.marked.mesh === this && this.block[h] === state.marked.block)
        colour = [0.45 * colour[0] + 0.55 * HIGHLIGHT[0], 0.45 * colour[1] + 0.55 * HIGHLIGHT[1], 0.45 * colour[2] + 0.55 * HIGHLIGHT[2]];
      for (i = 0; i < 4; ++i) {
        var at = 12 * s + 3 * i;
        for (var k = 0; k < 3; ++k) {
          pos[at + k] = P[3 * ids[i] + k];
          col[at + k] = colour[k];
        }
        nor[at] = nx / len; nor[at + 1] = ny / len; nor[at + 2] = nz / len;
      }
      var v = 4 * s;
      index[6 * s] = v; index[6 * s + 1] = v + 1; index[6 * s + 2] = v + 2;
      index[6 * s + 3] = v; index[6 * s + 4] = v + 2; index[6 * s + 5] = v + 3;
    }
    this.replace('surface', new THREE.Mesh(triangles({position: pos, normal: nor, color: col}, index), material));
    this.shownQuads = nq;
  };

  /// The singular curves as 6-sided tubes, each segment a prism a little
  /// longer than the segment so that joints close.
  Mesh.prototype.buildTubes = function (radius, material) {
    var V = this.curveVertices, O = this.curveOffsets, P = this.points, curves = this.data.curves;
    var segments = 0, c, e;
    for (c = 0; c + 1 < O.length; ++c) segments += Math.max(0, O[c + 1] - O[c] - 1);
    var SIDES = 6, pos = new Float32Array(segments * 2 * SIDES * 3), col = new Float32Array(segments * 2 * SIDES * 3);
    var index = new Uint32Array(segments * SIDES * 6), s = 0;
    var p = new THREE.Vector3(), q = new THREE.Vector3(), d = new THREE.Vector3(), u = new THREE.Vector3(), w = new THREE.Vector3();
    var up = new THREE.Vector3();
    for (c = 0; c + 1 < O.length; ++c) {
      var colour = rgb(curves[c].colour);
      for (e = O[c]; e + 1 < O[c + 1]; ++e, ++s) {
        p.fromArray(P, 3 * V[e]);
        q.fromArray(P, 3 * V[e + 1]);
        d.subVectors(q, p);
        var len = d.length() || 1;
        d.multiplyScalar(1 / len);
        p.addScaledVector(d, -0.5 * radius);
        q.addScaledVector(d, 0.5 * radius);
        up.set(Math.abs(d.x) < 0.9 ? 1 : 0, Math.abs(d.x) < 0.9 ? 0 : 1, 0);
        u.crossVectors(d, up).normalize();
        w.crossVectors(d, u);
        for (var r = 0; r < 2; ++r)
          for (var k = 0; k < SIDES; ++k) {
            var a = 2 * Math.PI * k / SIDES, at = 3 * ((2 * s + r) * SIDES + k), o = r ? q : p;
            pos[at] = o.x + radius * (Math.cos(a) * u.x + Math.sin(a) * w.x);
            pos[at + 1] = o.y + radius * (Math.cos(a) * u.y + Math.sin(a) * w.y);
            pos[at + 2] = o.z + radius * (Math.cos(a) * u.z + Math.sin(a) * w.z);
            col[at] = colour[0]; col[at + 1] = colour[1]; col[at + 2] = colour[2];
          }
        for (k = 0; k < SIDES; ++k) {
          var b0 = 2 * s * SIDES, n = (k + 1) % SIDES, ii = 6 * (s * SIDES + k);
          index[ii] = b0 + k; index[ii + 1] = b0 + n; index[ii + 2] = b0 + SIDES + n;
          index[ii + 3] = b0 + k; index[ii + 4] = b0 + SIDES + n; index[ii + 5] = b0 + SIDES + k;
        }
      }
    }
    this.replace('tubes', new THREE.Mesh(triangles({position: pos, color: col}, index), material));
    this.tubes.renderOrder = 10;
  };

  Mesh.prototype.buildBedges = function (material) {
    var V = this.bedgeVertices, O = this.bedgeOffsets, P = this.points, n = 0, c, e;
    for (c = 0; c + 1 < O.length; ++c) n += Math.max(0, O[c + 1] - O[c] - 1);
    var pos = new Float32Array(6 * n), s = 0;
    for (c = 0; c + 1 < O.length; ++c)
      for (e = O[c]; e + 1 < O[c + 1]; ++e, ++s)
        for (var k = 0; k < 3; ++k) {
          pos[6 * s + k] = P[3 * V[e] + k];
          pos[6 * s + 3 + k] = P[3 * V[e + 1] + k];
        }
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    this.bedges = new THREE.LineSegments(g, material);
    this.bedges.renderOrder = 5;
    this.scene.add(this.bedges);
  };

  // ---- the page --------------------------------------------------------------

  function main() {
    if (typeof THREE === 'undefined' || !THREE.OrbitControls) throw new Error('three.js did not load');
    var data = JSON.parse(document.getElementById('hexcmap-data').textContent);
    var options = hashOptions();
    var frame = data.frame;
    var meshes = data.meshes.map(function (m) { return new Mesh(m, frame); });
    var tDecoded = performance.now();
    var canvas = document.getElementById('canvas');
    var flat = options.flat === '1';
    var renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: !flat, preserveDrawingBuffer: true });
    if (!renderer.getContext()) throw new Error('no WebGL context');
    var tContext = performance.now();
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(BACKGROUND, 1);
    renderer.localClippingEnabled = true;

    var radius = 0.5 * Math.sqrt(frame.extent[0] * frame.extent[0] + frame.extent[1] * frame.extent[1] +
                                 frame.extent[2] * frame.extent[2]);
    var camera = new THREE.PerspectiveCamera(35, 1, radius / 100, radius * 100);
    var controls = new THREE.OrbitControls(camera, canvas);
    controls.enableDamping = false;
    controls.screenSpacePanning = true;

    var state = {
      layout: meshes.length === 2 ? (options.layout === '0' || options.layout === '1' ? options.layout : 'both') : '0',
      colourBy: ['component', 'block', 'sj'].indexOf(options.colour) >= 0 ? options.colour : 'component',
      axis: { x: 0, y: 1, z: 2 }[options.axis] !== undefined ? { x: 0, y: 1, z: 2 }[options.axis] : 0,
      peel: options.peel !== undefined ? Math.max(0, Math.min(1, parseFloat(options.peel) || 0)) : 1,
      flip: options.flip === '1',
      curves: options.curves !== '0',
      front: options.front !== '0',
      bedges: options.bedges !== '0',
      width: 30,
      lit: !flat,
      marked: null
    };
    var clip = new THREE.Plane(new THREE.Vector3(-1, 0, 0), 0);
    var faceOptions = {
      vertexColors: THREE.VertexColors, side: THREE.DoubleSide,
      polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1
    };
    var litMaterial = new THREE.MeshLambertMaterial(faceOptions), flatMaterial = new THREE.MeshBasicMaterial(faceOptions);
    var surfaceMaterial = state.lit ? litMaterial : flatMaterial;
    var tubeMaterial = new THREE.MeshBasicMaterial({ vertexColors: THREE.VertexColors, clippingPlanes: [] });
    var bedgeMaterial = new THREE.LineBasicMaterial({ color: BEDGE, clippingPlanes: [] });
    var ambient = 0.55, head = 0.45;  // white lights: a pixel is its colour times a factor in [0.55, 1]
    meshes.forEach(function (m) {
      m.scene.add(new THREE.AmbientLight(0xffffff, ambient));
      m.light = new THREE.DirectionalLight(0xffffff, head);
      m.scene.add(m.light);
      m.buildBedges(bedgeMaterial);
    });

    function views() {
      return state.layout === 'both' ? meshes.map(function (m, i) { return i; }) : [parseInt(state.layout, 10)];
    }

    var pending = false;
    function render() {
      pending = false;
      var w = canvas.clientWidth, h = canvas.clientHeight;
      if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio()))
        renderer.setSize(w, h, false);
      var shown = views(), vw = w / shown.length;
      camera.aspect = vw / h;
      camera.updateProjectionMatrix();
      renderer.setScissorTest(true);
      var labels = document.getElementById('labels'), rects = [], box = canvas.getBoundingClientRect();
      labels.innerHTML = '';
      shown.forEach(function (mi, slot) {
        var m = meshes[mi];
        m.light.position.copy(camera.position);
        m.tubes.visible = state.curves;
        m.bedges.visible = state.bedges;
        renderer.setViewport(slot * vw, 0, vw, h);
        renderer.setScissor(slot * vw, 0, vw, h);
        renderer.render(m.scene, camera);
        rects.push({ mesh: mi, x: Math.round(box.left + slot * vw), y: Math.round(box.top), w: Math.floor(vw), h: Math.floor(h) });
        if (meshes.length > 1) {
          var label = document.createElement('div');
          label.textContent = (mi === 0 ? 'input: ' : 'aligned: ') + m.name;
          label.style.left = (slot * vw + 8) + 'px';
          labels.appendChild(label);
        }
      });
      renderer.setScissorTest(false);
      // where each mesh is drawn, in CSS pixels of the page (for the test)
      document.getElementById('hexcmap-status').setAttribute('data-viewports', JSON.stringify(rects));
    }
    function requestRender() {
      if (!pending) {
        pending = true;
        requestAnimationFrame(render);
      }
    }

    function updatePeel() {
      var lo = -0.5 * frame.extent[state.axis], hi = 0.5 * frame.extent[state.axis];
      state.peelAt = lo + state.peel * (hi - lo);
      var active = state.peel < 1 || state.flip;
      clip.normal.set(0, 0, 0);
      clip.normal.setComponent(state.axis, state.flip ? 1 : -1);
      // the kept hexes reach half a hex past their centres
      var margin = 0.5 * meshes[0].edgeLength;
      clip.constant = state.flip ? -(state.peelAt - margin) : state.peelAt + margin;
      tubeMaterial.clippingPlanes = active ? [clip] : [];
      bedgeMaterial.clippingPlanes = active ? [clip] : [];
      tubeMaterial.needsUpdate = bedgeMaterial.needsUpdate = true;
    }
    function rebuildSurfaces() {
      updatePeel();
      meshes.forEach(function (m) { m.buildSurface(state, surfaceMaterial); });
      requestRender();
    }
    function rebuildTubes() {
      tubeMaterial.depthTest = !state.front;
      tubeMaterial.needsUpdate = true;
      // half the width slider of the mean edge, at most a few pixels' worth of the model
      meshes.forEach(function (m) {
        m.buildTubes(state.width / 100 * 0.5 * Math.min(m.edgeLength, 0.06 * radius), tubeMaterial);
      });
      requestRender();
    }

    function resetView() {
      var az = (options.az !== undefined ? parseFloat(options.az) : 35) * Math.PI / 180;
      var el = (options.el !== undefined ? parseFloat(options.el) : 25) * Math.PI / 180;
      var aspect = Math.max(0.3, (canvas.clientWidth / views().length) / Math.max(1, canvas.clientHeight));
      var fov = camera.fov * Math.PI / 180, fit = Math.min(fov, 2 * Math.atan(Math.tan(fov / 2) * aspect));
      var dist = 1.05 * radius / Math.sin(fit / 2);
      camera.position.set(dist * Math.cos(el) * Math.sin(az), dist * Math.sin(el), dist * Math.cos(el) * Math.cos(az));
      camera.up.set(0, 1, 0);
      controls.target.set(0, 0, 0);
      camera.lookAt(0, 0, 0);
      controls.update();
      requestRender();
    }

    // ---- controls ----
    function byId(id) { return document.getElementById(id); }
    if (meshes.length > 1) {
      byId('layout-row').hidden = false;
      Array.prototype.forEach.call(document.querySelectorAll('input[name=layout]'), function (r) {
        r.checked = r.value === state.layout;
        r.addEventListener('change', function () { state.layout = r.value; resetView(); });
      });
    }
    byId('colour-by').value = state.colourBy;
    byId('colour-by').addEventListener('change', function (e) { state.colourBy = e.target.value; rebuildSurfaces(); });
    byId('peel-axis').value = String(state.axis);
    byId('peel-axis').addEventListener('change', function (e) { state.axis = parseInt(e.target.value, 10); rebuildSurfaces(); });
    byId('peel').value = String(Math.round(state.peel * 1000));
    byId('peel').addEventListener('input', function (e) { state.peel = e.target.value / 1000; rebuildSurfaces(); });
    byId('peel-flip').checked = state.flip;
    byId('peel-flip').addEventListener('change', function (e) { state.flip = e.target.checked; rebuildSurfaces(); });
    byId('show-curves').checked = state.curves;
    byId('show-curves').addEventListener('change', function (e) { state.curves = e.target.checked; requestRender(); });
    byId('curves-front').checked = state.front;
    byId('curves-front').addEventListener('change', function (e) { state.front = e.target.checked; rebuildTubes(); });
    byId('lit').checked = state.lit;
    byId('lit').addEventListener('change', function (e) {
      state.lit = e.target.checked;
      surfaceMaterial = state.lit ? litMaterial : flatMaterial;
      rebuildSurfaces();
    });
    byId('show-bedges').checked = state.bedges;
    byId('show-bedges').addEventListener('change', function (e) { state.bedges = e.target.checked; requestRender(); });
    byId('curve-width').value = String(state.width);
    byId('curve-width').addEventListener('input', function (e) { state.width = parseFloat(e.target.value); rebuildTubes(); });
    byId('reset-view').addEventListener('click', resetView);
    controls.addEventListener('change', requestRender);
    window.addEventListener('resize', requestRender);

    // ---- picking: hover shows a block, click marks it ----
    var raycaster = new THREE.Raycaster(), pick = byId('pick');
    function pickAt(event) {
      var rect = canvas.getBoundingClientRect(), shown = views(), vw = rect.width / shown.length;
      var x = event.clientX - rect.left, y = event.clientY - rect.top;
      var slot = Math.min(shown.length - 1, Math.floor(x / vw)), m = meshes[shown[slot]];
      var ndc = new THREE.Vector2(((x - slot * vw) / vw) * 2 - 1, -(y / rect.height) * 2 + 1);
      camera.aspect = vw / rect.height;
      camera.updateProjectionMatrix();
      raycaster.setFromCamera(ndc, camera);
      var hit = raycaster.intersectObject(m.surface, false)[0];
      if (!hit || hit.faceIndex === undefined) return null;
      var hex = m.quadHex[Math.floor(hit.faceIndex / 2)];
      return { mesh: m, hex: hex, block: m.block[hex] };
    }
    function describe(p) {
      var s = p.mesh.blockSize, b = p.block;
      return (meshes.length > 1 ? p.mesh.name + ': ' : '') + 'block ' + b + ' (component ' + p.mesh.blockComponent[b] +
             '): ' + s[3 * b] + ' x ' + s[3 * b + 1] + ' x ' + s[3 * b + 2] + ', ' + p.mesh.blockHexes[b] +
             ' hexes; hex ' + p.hex + ', scaled Jacobian ' + p.mesh.sj[p.hex].toFixed(3);
    }
    function showPick(p) {
      var text = p ? describe(p) : state.marked ? describe(state.marked) : '';
      pick.textContent = text;
      pick.hidden = !text;
    }
    var hoverPending = null;
    canvas.addEventListener('pointermove', function (event) {
      if (event.buttons) return;
      if (hoverPending === null)
        hoverPending = requestAnimationFrame(function () { hoverPending = null; showPick(pickAt(event)); });
    });
    var down = null;
    canvas.addEventListener('pointerdown', function (e) { down = [e.clientX, e.clientY]; });
    canvas.addEventListener('pointerup', function (event) {
      if (!down || Math.abs(event.clientX - down[0]) + Math.abs(event.clientY - down[1]) > 4) return;
      var p = pickAt(event);
      state.marked = p && !(state.marked && state.marked.mesh === p.mesh && state.marked.block === p.block) ? p : null;
      showPick(p);
      rebuildSurfaces();
    });

    // ---- legend, histogram, what the page shows (for the test) ----
    var legend = byId('legend'), seen = {};
    meshes.forEach(function (m) {
      m.data.curves.forEach(function (c) { seen[c.type] = seen[c.type] || { colour: c.colour, counts: [0, 0] }; });
    });
    meshes.forEach(function (m, i) { m.data.curves.forEach(function (c) { seen[c.type].counts[i]++; }); });
    Object.keys(seen).sort().forEach(function (type) {
      var item = document.createElement('span');
      item.className = 'item';
      item.setAttribute('data-type', type);
      item.setAttribute('data-colour', seen[type].colour);
      item.innerHTML = '<span class="swatch" style="background:' + seen[type].colour + '"></span>' + type + ' (' +
                       (type[0] === 'I' ? 'interior' : 'boundary') + ' valence ' + type.slice(1) + '): ' +
                       seen[type].counts.slice(0, meshes.length).join(' / ');
      legend.appendChild(item);
    });
    if (!Object.keys(seen).length) legend.textContent = 'none';
    drawHistogram(meshes, byId('histogram'), byId('histogram-key'));
    var curveColours = {};
    Object.keys(seen).forEach(function (t) { curveColours[t] = seen[t].colour; });
    byId('hexcmap-palette').textContent = JSON.stringify({
      meshes: meshes.map(function (m) {
        return { name: m.name, components: m.data.palette, visible_components: m.data.visible_components };
      }),
      curves: curveColours,
      background: '#' + ('00000' + BACKGROUND.toString(16)).slice(-6),
      bedge: '#' + ('00000' + BEDGE.toString(16)).slice(-6)
    });

    rebuildSurfaces();
    rebuildTubes();
    resetView();
    var tBuilt = performance.now();
    render();  // the first frame now, not at the next animation frame
    renderer.getContext().finish();
    var status = byId('hexcmap-status'), ms = performance.now();
    // where the time went: decoding the buffers, making the WebGL context,
    // building the geometry, the first frame (compiling the shaders, drawing)
    status.setAttribute('data-decode-ms', (tDecoded - t0).toFixed(0));
    status.setAttribute('data-context-ms', (tContext - tDecoded).toFixed(0));
    status.setAttribute('data-build-ms', (tBuilt - tContext).toFixed(0));
    status.setAttribute('data-render-ms', (ms - tBuilt).toFixed(0));
    status.setAttribute('data-state', 'ready');
    status.setAttribute('data-ms', ms.toFixed(0));
    status.setAttribute('data-setup-ms', (ms - t0).toFixed(0));
    status.textContent = 'ready ' + ms.toFixed(0) + ' ms after the page started loading (' +
                         meshes.map(function (m) { return m.shownQuads + ' quads'; }).join(', ') + ')';
  }

  function drawHistogram(meshes, canvas, key) {
    var bins = 20, lo = 0;
    meshes.forEach(function (m) { if (m.data.sj_min < lo) lo = Math.floor(m.data.sj_min * 10) / 10; });
    lo = Math.max(-1, lo);
    var counts = meshes.map(function (m) {
      var c = new Array(bins).fill(0);
      for (var i = 0; i < m.nh; ++i) c[Math.max(0, Math.min(bins - 1, Math.floor((m.sj[i] - lo) / (1 - lo) * bins)))]++;
      return c;
    });
    var g = canvas.getContext('2d'), W = canvas.width, H = canvas.height, left = 34, bottom = 22, top = 8;
    var colours = ['#4477aa', '#ee7733'], top_fraction = 0;
    counts.forEach(function (c, i) { c.forEach(function (n) { top_fraction = Math.max(top_fraction, n / meshes[i].nh); }); });
    g.fillStyle = '#fff';
    g.fillRect(0, 0, W, H);
    g.strokeStyle = '#999';
    g.beginPath(); g.moveTo(left, top); g.lineTo(left, H - bottom); g.lineTo(W - 4, H - bottom); g.stroke();
    var bw = (W - left - 6) / bins;
    counts.forEach(function (c, i) {
      g.fillStyle = colours[i];
      c.forEach(function (n, b) {
        var hgt = top_fraction ? n / meshes[i].nh / top_fraction * (H - bottom - top) : 0;
        var x = left + b * bw + 1 + i * (bw - 2) / counts.length;
        g.fillRect(x, H - bottom - hgt, (bw - 2) / counts.length, hgt);
      });
    });
    g.fillStyle = '#444';
    g.font = '10px sans-serif';
    g.textAlign = 'center';
    for (var t = 0; t <= 4; ++t) {
      var v = lo + t * (1 - lo) / 4;
      g.fillText(v.toFixed(2), left + t * (W - left - 6) / 4, H - 8);
    }
    g.textAlign = 'right';
    g.fillText((100 * top_fraction).toFixed(0) + '%', left - 3, top + 8);
    g.fillText('0', left - 3, H - bottom);
    canvas.setAttribute('data-low', String(lo));
    canvas.setAttribute('data-counts', JSON.stringify(counts));
    key.innerHTML = meshes.map(function (m, i) {
      return '<span style="color:' + colours[i] + '">&#9632; ' + m.name.replace(/[&<>"']/g, function (ch) {
        return '&#' + ch.charCodeAt(0) + ';';
      }) + ' (min ' + m.data.sj_min.toFixed(3) + ', mean ' + m.data.sj_mean.toFixed(3) + ')</span>';
    }).join('');
  }

  try {
    main();
  } catch (e) {
    report('error: ' + (e && e.stack ? e.stack : e));
    var status = document.getElementById('hexcmap-status');
    status.setAttribute('data-state', 'failed');
    status.textContent = 'failed: ' + e;
  }
})();
