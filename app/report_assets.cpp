// The style sheet and the script of the `oitref report` page (report_command.h): the layout,
// and the viewer's wipe, flip, strategy and frame controls. The script reads each scene's
// images from its JSON block and sets every <img> from it, so that an image is embedded once.
#include "report_assets.h"

namespace oitref {

const char* const kReportCss = R"css(
body { font: 14px/1.4 system-ui, sans-serif; margin: 24px; color: #111; background: #fafafa; }
h1 { font-size: 22px; } h2 { font-size: 18px; margin-top: 32px; border-top: 1px solid #ccc; padding-top: 16px; }
code, .command { font: 12px ui-monospace, monospace; }
.command { background: #eee; padding: 6px; overflow-x: auto; white-space: pre-wrap; }
table { border-collapse: collapse; margin: 8px 0; }
th, td { padding: 2px 8px; border-bottom: 1px solid #ddd; text-align: right; }
th { background: #eee; } td:first-child, th:first-child { text-align: left; }
tr.fail td { background: #fdd; } td.pass { color: #060; } td.fail { color: #a00; font-weight: bold; }
.plots { display: flex; flex-wrap: wrap; gap: 12px; }
.plot { background: #fff; border: 1px solid #ddd; }
.plot .frame { fill: none; stroke: #999; } .plot .grid { stroke: #eee; }
.plot .tick, .plot .legend { font-size: 10px; fill: #333; } .plot .axis, .plot .title { font-size: 12px; }
.plot .line { fill: none; stroke-width: 1.5; } .plot circle.point:hover { r: 6; }
.plot circle.nonfinite { stroke: #a00; stroke-width: 2; }
.viewer { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
.controls { margin: 8px 0; display: flex; gap: 12px; align-items: center; flex-wrap: wrap; }
.compare { position: relative; display: inline-block; line-height: 0; border: 1px solid #999; }
.compare img { image-rendering: pixelated; min-width: 256px; max-width: 720px; height: auto; }
.maps img { image-rendering: pixelated; min-width: 160px; max-width: 360px; height: auto; }
.compare img.test { position: absolute; left: 0; top: 0; }
.compare .label { position: absolute; top: 4px; font: 12px system-ui; line-height: 1.2;
  background: rgba(0,0,0,.6); color: #fff; padding: 1px 4px; }
.compare .label.truth { left: 4px; }
.maps { display: flex; flex-wrap: wrap; gap: 8px; }
figure { margin: 0; } figcaption { font-size: 12px; color: #444; }
.gallery { display: flex; flex-wrap: wrap; gap: 8px; margin-top: 12px; }
.gallery figure { cursor: pointer; border: 2px solid transparent; }
.gallery figure.selected { border-color: #0072b2; }
.gallery img { width: 160px; image-rendering: pixelated; }
.note { color: #666; font-style: italic; }
)css";

const char* const kReportJs = R"js(
"use strict";
for (const section of document.querySelectorAll("section.scene")) {
  const block = section.querySelector("script.images");
  if (!block) continue;  // a run without images: its table and plots only
  const data = JSON.parse(block.textContent);
  const byId = new Map(data.strategies.map(s => [s.id, s]));
  const pick = section.querySelector("select.pick");
  const frameInput = section.querySelector("input.frame");
  const wipe = section.querySelector("input.wipe");
  const flip = section.querySelector("button.flip");
  const testImg = section.querySelector(".compare img.test");
  const truthImg = section.querySelector(".compare img.truth");
  const testLabel = section.querySelector(".compare .label.test");
  let flipped = false;
  const frame = () => (frameInput ? Number(frameInput.value) : 0);
  const at = (list) => (list && list.length ? list[Math.min(frame(), list.length - 1)] : "");
  const set = (img, uri) => { if (img && uri && img.src !== uri) img.src = uri; };
  function update() {
    const s = byId.get(pick.value);
    set(truthImg, at(data.truth.image));
    set(testImg, at(s.image));
    for (const role of ["error", "ssim", "flip"])
      set(section.querySelector("img.map-" + role), at(s[role]));
    set(section.querySelector("img.map-depth"), at(data.truth.depth_complexity));
    for (const fig of section.querySelectorAll(".gallery figure")) {
      const g = fig.dataset.id === "reference" ? data.truth : byId.get(fig.dataset.id);
      set(fig.querySelector("img"), at(g.image));
      fig.classList.toggle("selected", fig.dataset.id === pick.value);
    }
    const v = Number(wipe.value);
    testImg.style.clipPath = flipped ? "inset(0 0 0 100%)" : `inset(0 0 0 ${v}%)`;
    testLabel.textContent = flipped ? "reference" : s.id;
    testLabel.style.left = flipped ? "4px" : `calc(${v}% + 4px)`;
    const out = section.querySelector("output.frame");
    if (out) out.textContent = "frame " + (data.first_frame + frame());
  }
  pick.addEventListener("change", update);
  wipe.addEventListener("input", update);
  if (frameInput) frameInput.addEventListener("input", update);
  flip.addEventListener("click", () => { flipped = !flipped; update(); });
  for (const fig of section.querySelectorAll(".gallery figure"))
    if (fig.dataset.id !== "reference")
      fig.addEventListener("click", () => { pick.value = fig.dataset.id; update(); });
  update();
}
)js";

}  // namespace oitref
