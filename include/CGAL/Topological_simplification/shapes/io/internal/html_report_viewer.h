// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The HTML report's style sheet and its 3D viewer: WebGL 2, no library, no
// network. The viewer reads the mesh from base64 blocks of the page
// (16-bit points, 32-bit triangles grouped by label: unchanged, cut, filled),
// draws each group flat-shaded in its colour, orbits on drag, zooms on the wheel, resets on a
// double click, and shows or hides unchanged faces, cuts and fills (also
// from the address: #hide=unchanged,cuts,fills).
//
// For tests and tools it stamps the page's body: data-viewer = "drawn" (or
// "failed"), data-first-frame-ms (navigation start to the first finished
// frame), data-context-ms (of which the browser took to make the WebGL
// context), data-canvas-rect (x,y,w,h in CSS pixels) and data-errors (the
// script errors seen).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_HTML_REPORT_VIEWER_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_HTML_REPORT_VIEWER_H

namespace CGAL {
namespace Topological_simplification {
namespace internal {

inline const char* html_report_style()
{
  return R"CSS(
body { font-family: Helvetica, Arial, sans-serif; font-size: 14px; color: #222; margin: 0; background: #fff; }
header { padding: 10px 18px; border-bottom: 1px solid #ddd; }
header h1 { font-size: 18px; margin: 0 0 4px 0; }
.ok { color: #1a7f37; font-weight: bold; }
.failed { color: #c62828; font-weight: bold; }
main { display: grid; grid-template-columns: minmax(420px, 3fr) minmax(320px, 2fr); gap: 18px; padding: 12px 18px; }
#viewer { position: relative; }
#view { width: 100%; height: 560px; display: block; border: 1px solid #ddd; cursor: grab; }
#viewer .controls { margin: 6px 0; }
#viewer .controls label { margin-right: 14px; }
.swatch { display: inline-block; width: 11px; height: 11px; border: 1px solid #888; vertical-align: -1px; }
table { border-collapse: collapse; margin: 4px 0 14px 0; }
th, td { border: 1px solid #ddd; padding: 3px 8px; text-align: right; }
th { background: #f4f4f4; }
td.name, th.name { text-align: left; }
h2 { font-size: 15px; margin: 14px 0 4px 0; }
.note { color: #666; font-size: 12px; }
section.wide { padding: 0 18px 18px 18px; }
pre { background: #f7f7f7; padding: 8px; overflow: auto; max-height: 420px; font-size: 12px; }
)CSS";
}

inline const char* html_report_viewer_script()
{
  return R"JS(
(function () {
  'use strict';
  var body = document.body, errors = [];
  function stamp() { body.dataset.errors = String(errors.length); }
  window.addEventListener('error', function (e) { errors.push(String(e.message)); stamp(); });
  stamp();
  function fail(why) {
    document.getElementById('viewer-status').textContent = 'The 3D view is not available: ' + why;
    body.dataset.viewer = 'failed';
  }
  // The browser's own base64 decoder where it has one (it is many times
  // faster than a loop over atob()'s characters).
  function bytes(id) {
    var text = document.getElementById(id).textContent;
    if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text.trim());
    var bin = atob(text.replace(/\s+/g, '')), out = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
    return out;
  }
  var little = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
  // The page's words are little-endian.
  function words(id, size) {
    var b = bytes(id), n = b.length / size;
    if (little) return size === 2 ? new Uint16Array(b.buffer, 0, n) : new Uint32Array(b.buffer, 0, n);
    var view = new DataView(b.buffer), out = size === 2 ? new Uint16Array(n) : new Uint32Array(n);
    for (var i = 0; i < n; ++i) out[i] = size === 2 ? view.getUint16(2 * i, true) : view.getUint32(4 * i, true);
    return out;
  }

  var canvas = document.getElementById('view'), started = performance.now();
  // No multisampling: a software renderer (SwiftShader, headless browsers) takes
  // twice as long for it, and flat faces need it only at the silhouette.
  var gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true });
  body.dataset.contextMs = String(Math.round(performance.now() - started));
  if (!gl) { fail('this browser has no WebGL 2.'); return; }

  // The points (16 bits across the bounding cube) are shared; the triangles
  // come grouped by label (unchanged, cut, filled), each group drawn in its
  // colour.
  var points = words('mesh-points', 2), triangles = words('mesh-triangles', 4);
  var groups = JSON.parse(canvas.dataset.groups), colours = JSON.parse(canvas.dataset.colours);
  var radius = 1e-4; // squared, until the end of the loop
  for (var i = 0; i < points.length; i += 3) {
    var r2 = 0;
    for (var k = 0; k < 3; ++k) { var x = points[i + k] / 32767.5 - 1; r2 += x * x; }
    radius = Math.max(radius, r2);
  }
  radius = Math.sqrt(radius);

  function shader(type, source) {
    var s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
    return s;
  }
  var program = gl.createProgram();
  gl.attachShader(program, shader(gl.VERTEX_SHADER, [
    '#version 300 es',
    'in vec3 position;', // normalized: 0..1 across the bounding cube
    'uniform mat4 view, projection;',
    'out vec3 eye;',
    'void main() { vec4 p = view * vec4(2.0 * position - 1.0, 1.0); eye = p.xyz; gl_Position = projection * p; }'
  ].join('\n')));
  gl.attachShader(program, shader(gl.FRAGMENT_SHADER, [
    '#version 300 es',
    'precision highp float;',
    'in vec3 eye;',
    'uniform vec3 base;',
    'out vec4 colour;',
    'void main() {',
    '  vec3 n = normalize(cross(dFdx(eye), dFdy(eye)));', // the face's own normal: flat shading
    '  float shade = 0.35 + 0.65 * abs(dot(n, normalize(vec3(0.3, 0.5, 0.8))));',
    '  colour = vec4(base * shade, 1.0); }'].join('\n')));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
  gl.useProgram(program);
  var at = gl.getAttribLocation(program, 'position');
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, points, gl.STATIC_DRAW);
  gl.enableVertexAttribArray(at);
  gl.vertexAttribPointer(at, 3, gl.UNSIGNED_SHORT, true, 0, 0);
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, triangles, gl.STATIC_DRAW);
  var u = {};
  ['view', 'projection', 'base'].forEach(function (n) { u[n] = gl.getUniformLocation(program, n); });
  gl.enable(gl.DEPTH_TEST);

  // The camera orbits the centre, z up, angles as in matplotlib's view_init().
  // The bounding sphere fills 92 % of the view's height at first.
  var home = { elevation: 30, azimuth: 45, distance: radius / Math.sin(0.92 * 17.5 * Math.PI / 180) };
  var camera = Object.assign({}, home);
  function look() {
    var el = camera.elevation * Math.PI / 180, az = camera.azimuth * Math.PI / 180;
    var t = [Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el)];
    var r = [-Math.sin(az), Math.cos(az), 0];
    var up = [t[1] * r[2] - t[2] * r[1], t[2] * r[0] - t[0] * r[2], t[0] * r[1] - t[1] * r[0]];
    var d = camera.distance;
    // Rows right, up, towards (column-major for WebGL), then back by d.
    return new Float32Array([r[0], up[0], t[0], 0, r[1], up[1], t[1], 0, r[2], up[2], t[2], 0, 0, 0, -d, 1]);
  }
  function perspective(aspect) {
    var f = 1 / Math.tan(17.5 * Math.PI / 180), near = 0.05, far = 50;
    return new Float32Array([f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1,
                             0, 0, 2 * far * near / (near - far), 0]);
  }
  var boxes = { unchanged: 'show-unchanged', cut: 'show-cuts', fill: 'show-fills' };
  // '#hide=unchanged,cuts,fills' in the address starts with those hidden (a
  // view to link to).
  var hide = /(?:^#|&)hide=([^&]*)/.exec(location.hash);
  if (hide) hide[1].split(',').forEach(function (k) {
    var id = { unchanged: boxes.unchanged, cuts: boxes.cut, fills: boxes.fill }[k];
    if (id) document.getElementById(id).checked = false;
  });
  function draw() {
    var w = canvas.clientWidth, h = canvas.clientHeight, scale = window.devicePixelRatio || 1;
    if (canvas.width !== Math.round(w * scale) || canvas.height !== Math.round(h * scale)) {
      canvas.width = Math.round(w * scale);
      canvas.height = Math.round(h * scale);
    }
    gl.viewport(0, 0, canvas.width, canvas.height);
    gl.clearColor(1, 1, 1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.uniformMatrix4fv(u.view, false, look());
    gl.uniformMatrix4fv(u.projection, false, perspective(canvas.width / Math.max(1, canvas.height)));
    var first = 0;
    [boxes.unchanged, boxes.cut, boxes.fill].forEach(function (id, g) {
      if (document.getElementById(id).checked && groups[g] > 0) {
        gl.uniform3fv(u.base, colours.slice(3 * g, 3 * g + 3));
        gl.drawElements(gl.TRIANGLES, 3 * groups[g], gl.UNSIGNED_INT, 12 * first);
      }
      first += groups[g];
    });
  }
  var pending = false;
  function redraw() { if (!pending) { pending = true; requestAnimationFrame(function () { pending = false; draw(); }); } }
  Object.keys(boxes).forEach(function (k) { document.getElementById(boxes[k]).addEventListener('change', redraw); });
  var drag = null;
  canvas.addEventListener('pointerdown', function (e) { drag = { x: e.clientX, y: e.clientY }; canvas.setPointerCapture(e.pointerId); });
  canvas.addEventListener('pointerup', function () { drag = null; });
  canvas.addEventListener('pointermove', function (e) {
    if (!drag) return;
    camera.azimuth -= 0.4 * (e.clientX - drag.x);
    camera.elevation = Math.max(-89, Math.min(89, camera.elevation + 0.4 * (e.clientY - drag.y)));
    drag = { x: e.clientX, y: e.clientY };
    redraw();
  });
  canvas.addEventListener('wheel', function (e) {
    e.preventDefault();
    camera.distance = Math.max(1.05 * radius, Math.min(30 * radius, camera.distance * Math.exp(0.001 * e.deltaY)));
    redraw();
  }, { passive: false });
  canvas.addEventListener('dblclick', function () { camera = Object.assign({}, home); redraw(); });
  window.addEventListener('resize', redraw);

  draw();
  var probe = new Uint8Array(4);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, probe); // waits for the frame to finish
  var rect = canvas.getBoundingClientRect();
  body.dataset.canvasRect = [rect.left + window.scrollX, rect.top + window.scrollY, rect.width, rect.height]
    .map(Math.round).join(',');
  body.dataset.firstFrameMs = String(Math.round(performance.now()));
  body.dataset.viewer = 'drawn';
})();
)JS";
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_HTML_REPORT_VIEWER_H
