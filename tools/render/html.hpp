#pragma once
// The plan viewer page: one self-contained HTML file (inline SVG, CSS and
// script; nothing loaded from the network). Every frame is an SVG group, and
// the script shows one at a time under a slider and prev/next buttons (also
// the arrow keys). Fragment options, for tests and screenshots: `#step=K`
// opens state K; `#selftest` first presses "next" through every frame and
// "prev" back, checking what is shown. The outcome goes to the element
// #status and to the title ("N steps", "selftest ok: N steps" or "error: …").
#include <string>
#include <string_view>

#include "scene.hpp"
#include "svg.hpp"

namespace hybrid::render {

namespace detail {
inline constexpr std::string_view page_style = R"css(
body { font-family: sans-serif; margin: 16px; color: #222; background: #fff; }
h1 { font-size: 18px; margin: 0 0 8px; }
#controls { display: flex; align-items: center; gap: 8px; margin: 8px 0; }
#slider { flex: 1; max-width: 480px; }
#caption { font-size: 15px; margin: 4px 0; min-height: 1.3em; }
#legend { font-size: 12px; color: #555; margin: 4px 0; padding-left: 18px; }
#status { font-size: 11px; color: #999; }
)css";

inline constexpr std::string_view page_script = R"js(
(function () {
  const status = document.getElementById('status');
  function report(text) { status.textContent = text; document.title = text; }
  window.addEventListener('error', function (e) { report('error: ' + e.message); });
  try {
    const frames = Array.from(document.querySelectorAll('#plan g.frame'));
    const slider = document.getElementById('slider');
    const prev = document.getElementById('prev'), next = document.getElementById('next');
    const caption = document.getElementById('caption'), counter = document.getElementById('counter');
    const steps = frames.length - 1;
    let current = 0;
    function show(k) {
      current = Math.max(0, Math.min(steps, k));
      frames.forEach(function (f, i) { f.setAttribute('visibility', i === current ? 'visible' : 'hidden'); });
      slider.value = String(current);
      caption.textContent = frames[current].dataset.caption;
      counter.textContent = 'state ' + current + ' / ' + steps;
      prev.disabled = current === 0;
      next.disabled = current === steps;
    }
    slider.max = String(steps);
    slider.addEventListener('input', function () { show(Number(slider.value)); });
    prev.addEventListener('click', function () { show(current - 1); });
    next.addEventListener('click', function () { show(current + 1); });
    document.addEventListener('keydown', function (e) {
      if (e.key === 'ArrowLeft') show(current - 1);
      if (e.key === 'ArrowRight') show(current + 1);
    });
    function expectShown(k) {
      const visible = frames.filter(function (f) { return f.getAttribute('visibility') === 'visible'; });
      if (visible.length !== 1 || visible[0] !== frames[k] || Number(slider.value) !== k ||
          caption.textContent !== frames[k].dataset.caption)
        throw new Error('state ' + k + ' is not the one shown');
    }
    function selftest() {
      show(0);
      for (let k = 0; k <= steps; ++k) {
        expectShown(k);
        if (k < steps) next.click();
      }
      if (!next.disabled) throw new Error('"next" is enabled on the last state');
      for (let k = steps; k > 0; --k) prev.click();
      expectShown(0);
      if (!prev.disabled) throw new Error('"prev" is enabled on the first state');
      return 'selftest ok: ' + steps + ' steps';
    }
    if (frames.length === 0) throw new Error('the page has no frames');
    const options = new URLSearchParams(location.hash.slice(1));
    show(0);
    const outcome = options.has('selftest') ? selftest() : steps + ' steps';
    if (options.has('step')) show(Number(options.get('step')));
    report(outcome);
  } catch (e) {
    report('error: ' + e.message);
  }
})();
)js";
} // namespace detail

inline std::string html_page(const scene& sc) {
    const view& v = sc.area;
    const std::string w = detail::number(v.pixel_width()), h = detail::number(v.pixel_height());
    std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                      escape_xml(sc.title) + "</title>\n<style>" + std::string(detail::page_style) +
                      std::string(stylesheet) + "</style>\n</head>\n<body>\n<h1>" + escape_xml(sc.title) + "</h1>\n";
    out += "<svg id=\"plan\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
           "\" viewBox=\"0 0 " + w + " " + h + "\">\n<g class=\"background\">\n" + svg_elements(v, sc.background) +
           "</g>\n";
    for (std::size_t k = 0; k < sc.frames.size(); ++k)
        out += "<g class=\"frame\" data-caption=\"" + escape_xml(sc.frames[k].caption) + "\" visibility=\"" +
               (k == 0 ? "visible" : "hidden") + "\">\n" + svg_elements(v, sc.frames[k].shapes) + "</g>\n";
    out += "</svg>\n<div id=\"controls\"><button id=\"prev\" type=\"button\">&#9664; prev</button>"
           "<input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" aria-label=\"state\">"
           "<button id=\"next\" type=\"button\">next &#9654;</button><span id=\"counter\"></span></div>\n"
           "<p id=\"caption\"></p>\n<ul id=\"legend\">\n";
    for (const auto& line : sc.legend) out += "<li>" + escape_xml(line) + "</li>\n";
    out += "</ul>\n<p id=\"status\">the script did not run</p>\n<script>" + std::string(detail::page_script) +
           "</script>\n</body>\n</html>\n";
    return out;
}

} // namespace hybrid::render
