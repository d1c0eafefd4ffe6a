// The replay section's markup and script. The script draws everything into one canvas: the parts
// that never change (floor, walls, static obstacles, global plan) once into an off-screen canvas,
// then per draw that image, the movers, the trail so far, the band and the footprints, and beside it
// a recorded run's camera thumbnail of that time. Playing
// moves the slider and dispatches its input event, so play, drag and ?t= take the same path.
#include "lightnav/report/replay.h"

namespace lightnav::report {
namespace {

const char* kReplayControls = R"(<div id="replay">
<div class="replay-controls"><button id="replay-play" type="button">play</button>
<input id="replay-slider" type="range" min="0" max="0" step="any" value="0" aria-label="replay time">
<span id="replay-clock">t = 0.00 s</span>
<label>speed <select id="replay-speed"><option value="1">1x</option><option value="2">2x</option><option value="4" selected>4x</option><option value="8">8x</option></select></label></div>
<div class="replay-view"><canvas id="replay-canvas" width="400" height="300"></canvas>
<figure id="replay-camera" hidden><img id="replay-frame" alt="camera frame"><figcaption id="replay-frame-clock"></figcaption></figure></div>
<p class="replay-legend"><span style="color:#969696">&#9632; obstacle (mapped)</span> <span style="color:#e6a078">&#9632; obstacle (not in map)</span>
<span style="color:#285adc">- - global plan</span> <span style="color:#10a050">&#9473; local band</span>
<span style="color:#c81e1e">&#9473; true pose, trail</span> <span style="color:#1e64c8">&#9632; estimated pose, trail (vslam)</span></p>
)";

const char* kReplayScript = R"(<script>
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('replay-data').textContent);
  var canvas = document.getElementById('replay-canvas'), ctx = canvas.getContext('2d');
  var slider = document.getElementById('replay-slider'), clock = document.getElementById('replay-clock');
  var playButton = document.getElementById('replay-play'), speed = document.getElementById('replay-speed');
  var n = data.t.length, room = data.room, margin = 12;
  if (n === 0) { clock.textContent = 'no samples'; return; }
  var scale = Math.min(880 / (room[2] - room[0]), 620 / (room[3] - room[1]));
  canvas.width = Math.round((room[2] - room[0]) * scale) + 2 * margin;
  canvas.height = Math.round((room[3] - room[1]) * scale) + 2 * margin;
  slider.min = data.t[0];
  slider.max = data.t[n - 1];
  slider.value = data.t[0];
  function px(x) { return margin + (x - room[0]) * scale; }
  function py(y) { return margin + (room[3] - y) * scale; }

  // Polyline through the points (x, y) at flat[k*stride], for k in [0, count).
  function polyline(c, flat, stride, count) {
    c.beginPath();
    for (var k = 0; k < count; ++k) {
      var x = flat[k * stride], y = flat[k * stride + 1];
      if (x === null) continue;
      if (k === 0) c.moveTo(px(x), py(y)); else c.lineTo(px(x), py(y));
    }
    c.stroke();
  }
  function rectPath(c, x, y, yaw, l, w) {
    var cs = Math.cos(yaw), sn = Math.sin(yaw), corners = [[l, w], [-l, w], [-l, -w], [l, -w]];
    c.beginPath();
    for (var k = 0; k < 4; ++k) {
      var a = corners[k][0] / 2, b = corners[k][1] / 2;
      var X = x + a * cs - b * sn, Y = y + a * sn + b * cs;
      if (k === 0) c.moveTo(px(X), py(Y)); else c.lineTo(px(X), py(Y));
    }
    c.closePath();
  }
  function drawObstacle(c, o, i) {
    var k = o.at.length > 2 ? 2 * i : 0, x = o.at[k], y = o.at[k + 1];
    c.fillStyle = o.mapped ? '#969696' : '#e6a078';
    c.strokeStyle = '#3c3c3c';
    c.lineWidth = 1;
    if (o.shape === 'cylinder') {
      c.beginPath();
      c.arc(px(x), py(y), o.size[0] / 2 * scale, 0, 2 * Math.PI);
      c.fill();
      return;
    }
    rectPath(c, x, y, o.yaw, o.size[0], o.size[1]);
    c.fill();
    c.stroke();
  }
  function drawCar(pose, k, colour, filled) {
    rectPath(ctx, pose[k], pose[k + 1], pose[k + 2], data.car[0], data.car[1]);
    ctx.lineWidth = 2;
    ctx.strokeStyle = colour;
    if (filled) { ctx.fillStyle = colour + '55'; ctx.fill(); }
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(px(pose[k]), py(pose[k + 1]));
    ctx.lineTo(px(pose[k] + 0.8 * data.car[0] * Math.cos(pose[k + 2])), py(pose[k + 1] + 0.8 * data.car[0] * Math.sin(pose[k + 2])));
    ctx.stroke();
  }

  // What never changes, once.
  var still = document.createElement('canvas');
  still.width = canvas.width;
  still.height = canvas.height;
  var s = still.getContext('2d');
  s.fillStyle = '#fff';
  s.fillRect(0, 0, still.width, still.height);
  s.fillStyle = '#f8f8f8';
  s.fillRect(px(room[0]), py(room[3]), (room[2] - room[0]) * scale, (room[3] - room[1]) * scale);
  s.strokeStyle = '#e4e4e4';
  s.lineWidth = 1;
  for (var gx = Math.ceil(room[0]); gx <= room[2]; ++gx) polyline(s, [gx, room[1], gx, room[3]], 2, 2);
  for (var gy = Math.ceil(room[1]); gy <= room[3]; ++gy) polyline(s, [room[0], gy, room[2], gy], 2, 2);
  s.strokeStyle = '#282828';
  s.lineWidth = 3;
  s.strokeRect(px(room[0]), py(room[3]), (room[2] - room[0]) * scale, (room[3] - room[1]) * scale);
  var movers = [];
  data.obstacles.forEach(function (o) {
    if (o.at.length > 2) {
      movers.push(o);
      s.strokeStyle = o.mapped ? '#969696' : '#e6a078';
      s.lineWidth = 1;
      polyline(s, o.path, 2, o.path.length / 2);
    } else {
      drawObstacle(s, o, 0);
    }
  });
  s.setLineDash([8, 6]);
  s.strokeStyle = '#285adc';
  s.lineWidth = 1.5;
  polyline(s, data.plan, 2, data.plan.length / 2);
  s.setLineDash([]);
  [[data.start, '#148c14'], [data.goal, '#aa00aa']].forEach(function (m) {
    s.strokeStyle = m[1];
    s.lineWidth = 3;
    s.beginPath();
    s.moveTo(px(m[0][0]) - 6, py(m[0][1]) - 6); s.lineTo(px(m[0][0]) + 6, py(m[0][1]) + 6);
    s.moveTo(px(m[0][0]) - 6, py(m[0][1]) + 6); s.lineTo(px(m[0][0]) + 6, py(m[0][1]) - 6);
    s.stroke();
  });

  // A recorded run's camera: the last thumbnail at or before the replay time (a frame is kept every
  // quarter second, the replay steps every tenth). Its <img> says which one it shows (data-time) and,
  // once decoded, its size (data-decoded), the test hook.
  var frames = data.frames, frameImg = document.getElementById('replay-frame'), shownFrame = -1;
  if (frames && frames.t.length) {
    document.getElementById('replay-camera').hidden = false;
    frameImg.addEventListener('load', function () {
      frameImg.setAttribute('data-decoded', frameImg.naturalWidth + 'x' + frameImg.naturalHeight);
    });
  }
  function showFrame(t) {
    if (!frames || !frames.t.length) return;
    var lo = 0, hi = frames.t.length - 1;
    while (lo < hi) { var mid = (lo + hi + 1) >> 1; if (frames.t[mid] <= t + 1e-9) lo = mid; else hi = mid - 1; }
    if (lo === shownFrame) return;
    shownFrame = lo;
    frameImg.src = frames.image[lo];
    frameImg.setAttribute('data-time', frames.t[lo]);
    document.getElementById('replay-frame-clock').textContent = 'camera at t = ' + frames.t[lo].toFixed(2) + ' s';
  }

  function draw(i) {
    ctx.drawImage(still, 0, 0);
    movers.forEach(function (o) { drawObstacle(ctx, o, i); });
    ctx.lineWidth = 2;
    ctx.strokeStyle = '#c81e1e';
    polyline(ctx, data.truth, 3, i + 1);
    var est = data.estimate && data.estimate[3 * i] !== null;
    if (data.estimate) {
      ctx.setLineDash([4, 3]);
      ctx.strokeStyle = '#1e64c8';
      polyline(ctx, data.estimate, 3, i + 1);
      ctx.setLineDash([]);
    }
    if (data.band && data.band[i].length) {
      ctx.strokeStyle = '#10a050';
      ctx.lineWidth = 2;
      polyline(ctx, data.band[i], 2, data.band[i].length / 2);
    }
    drawCar(data.truth, 3 * i, '#c81e1e', !data.estimate);
    if (est) drawCar(data.estimate, 3 * i, '#1e64c8', true);
    // The test hook: the pose the car drove on, as drawn.
    var pose = est ? data.estimate : data.truth;
    canvas.setAttribute('data-pose', est ? 'estimate' : 'truth');
    canvas.setAttribute('data-time', data.t[i]);
    canvas.setAttribute('data-x', pose[3 * i]);
    canvas.setAttribute('data-y', pose[3 * i + 1]);
    canvas.setAttribute('data-yaw', pose[3 * i + 2]);
    clock.textContent = 't = ' + data.t[i].toFixed(2) + ' s';
    showFrame(data.t[i]);
  }
  // The replay time nearest to t.
  function nearest(t) {
    var lo = 0, hi = n - 1;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (data.t[mid] < t) lo = mid + 1; else hi = mid; }
    return lo > 0 && t - data.t[lo - 1] < data.t[lo] - t ? lo - 1 : lo;
  }
  slider.addEventListener('input', function () { draw(nearest(parseFloat(slider.value))); });

  var playing = false, wall = 0;
  function setPlaying(on) { playing = on; playButton.textContent = on ? 'pause' : 'play'; }
  function frame(now) {
    if (!playing) return;
    var t = parseFloat(slider.value) + (now - wall) / 1000 * parseFloat(speed.value);
    wall = now;
    if (t >= data.t[n - 1]) { t = data.t[n - 1]; setPlaying(false); }
    slider.value = t;
    slider.dispatchEvent(new Event('input'));
    if (playing) requestAnimationFrame(frame);
  }
  playButton.addEventListener('click', function () {
    if (playing) { setPlaying(false); return; }
    if (parseFloat(slider.value) >= data.t[n - 1]) slider.value = data.t[0];
    setPlaying(true);
    wall = performance.now();
    requestAnimationFrame(frame);
  });
  var asked = new URLSearchParams(window.location.search).get('t');
  if (asked !== null) slider.value = asked;
  slider.dispatchEvent(new Event('input'));
})();
</script>
</div>
)";

// JSON inside <script>: "</" would end the element early.
std::string scriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += "\\";
  }
  return out;
}

}  // namespace

std::string replaySectionHtml(const std::string& replay_json) {
  return std::string(kReplayControls) + "<script type=\"application/json\" id=\"replay-data\">" + scriptSafe(replay_json) +
         "</script>\n" + kReplayScript;
}

}  // namespace lightnav::report
