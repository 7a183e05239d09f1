/* overcon atlas: index filters and the 3-D motion player (no network, no dependencies but plotly.js). */
(function () {
  "use strict";

  function setupIndex() {
    var form = document.getElementById("filters");
    if (!form) { return; }
    var rows = Array.prototype.slice.call(document.querySelectorAll("tr[data-kind]"));
    function apply() {
      var cls = form.elements.cls.value, m = form.elements.m.value, group = form.elements.group.value;
      var column = form.elements.column.value, full = form.elements.full.checked;
      var q = form.elements.q.value.trim().toLowerCase();
      var shown = {}, all = 0;
      rows.forEach(function (tr) {
        var d = tr.dataset;
        var ok = (!cls || d.cls === cls) && (!m || d.m === m) && (!column || d.column === column) &&
          (!group || (" " + d.groups + " ").indexOf(" " + group + " ") >= 0) &&
          (!full || d.full === "1") && (!q || d.search.indexOf(q) >= 0);
        tr.hidden = !ok;
        if (ok) { shown[d.kind] = (shown[d.kind] || 0) + 1; all += 1; }
      });
      Array.prototype.forEach.call(document.querySelectorAll("[id^=shown-]"), function (el) {
        var kind = el.id.slice(6);
        el.textContent = kind === "all" ? all + " rows shown in all sections" : String(shown[kind] || 0);
      });
    }
    form.addEventListener("input", apply);
    form.addEventListener("change", apply);
    form.addEventListener("submit", function (e) { e.preventDefault(); });
    apply();
  }

  function setupViewer() {
    var box = document.getElementById("scene");
    if (!box || typeof Plotly === "undefined") { return null; }
    var spec = JSON.parse(document.getElementById("scene-data").textContent);
    var slider = document.getElementById("frame"), out = document.getElementById("frame-no");
    var play = document.getElementById("play");
    var n = spec.frames.length, k = 0, timer = null, busy = false;
    var config = { displaylogo: false, responsive: true, scrollZoom: true };
    function show(i) {
      k = ((i % n) + n) % n;
      slider.value = String(k);
      out.textContent = (k + 1) + " / " + n;
      box.dataset.frame = String(k);
      busy = true;
      return Plotly.animate(box, [spec.frames[k].name], {
        mode: "immediate", frame: { duration: 0, redraw: true }, transition: { duration: 0 }
      }).then(function () { busy = false; }, function () { busy = false; });
    }
    function stop() {
      if (timer !== null) { clearInterval(timer); timer = null; }
      play.dataset.state = "paused"; play.textContent = "Play"; play.setAttribute("aria-label", "Play");
    }
    function start() {
      if (timer !== null) { return; }
      play.dataset.state = "playing"; play.textContent = "Pause"; play.setAttribute("aria-label", "Pause");
      timer = setInterval(function () { if (!busy) { show(k + 1); } }, 90);
    }
    return Plotly.newPlot(box, spec.data, spec.layout, config).then(function () {
      return Plotly.addFrames(box, spec.frames);
    }).then(function () {
      play.addEventListener("click", function () { if (timer === null) { start(); } else { stop(); } });
      document.getElementById("step-back").addEventListener("click", function () { stop(); show(k - 1); });
      document.getElementById("step-fwd").addEventListener("click", function () { stop(); show(k + 1); });
      slider.addEventListener("input", function () { stop(); show(parseInt(slider.value, 10)); });
      box.dataset.ready = "1";
    });
  }

  function ready() {
    setupIndex();
    var v = setupViewer();
    var done = function () {
      var root = document.documentElement;
      root.dataset.readyMs = String(Math.round(performance.now()));  // read by benchmarks/bench_atlas.py
      root.dataset.ready = "1";
    };
    if (v && v.then) { v.then(done, done); } else { done(); }
  }
  if (document.readyState === "loading") { document.addEventListener("DOMContentLoaded", ready); } else { ready(); }
}());
