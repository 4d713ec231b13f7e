#!/usr/bin/env bash
# A textured frame exported by oitref, rendered by OpenGL (Mesa's llvmpipe) with GLSL texture()
# and the frame's samplers, and validated against oitref's ground truth with `validate --image`
# (docs/interop.md "An exported frame in OpenGL"). Installs Mesa's EGL and OpenGL packages if
# missing, builds the GL peer (bench/peers/llvmpipe) and oitref, exports
# bench/peers/llvmpipe/textured-unlit.json at 1024x1024, and renders it four ways:
#   texture-8bit      texture() on 8-bit sRGB textures: what an engine does;
#   llvmpipe-lod      textureLod at llvmpipe's own approximation of the level of detail,
#                     computed in GLSL: it must give texture()'s image (the explanation);
#   vulkan-lod        textureLod at the Vulkan specification's level of detail, oitref's;
#   vulkan-lod-float  that, on float textures of the codes decoded on the CPU.
# Each must pass `validate --image` within its bound (below), and llvmpipe-lod must equal
# texture-8bit within 1e-4 but on 0.01 % of the pixels; prints a table of the pixels over each
# threshold. Exit 0 when all pass, 3 when one fails. Argument: the work folder (default
# build/llvmpipe-textured).
set -euo pipefail
cd "$(dirname "$0")/.."
work="${1:-build/llvmpipe-textured}"
bash bench/peers/llvmpipe/setup.sh oitref
oitref=build/app/oitref
peer=build/peer-llvmpipe/llvmpipe_peer

rm -rf "$work"
mkdir -p "$work"
"$oitref" export --scene bench/peers/llvmpipe/textured-unlit.json --out "$work/frame"

# variant, peer options, the bound --fail and --failpercent: the largest difference the
# variant's remaining causes explain, and the share of pixels where an exact tie or threshold
# may go either way (docs/interop.md gives the measurements these come from).
variants=(
  "texture-8bit|--lod implicit --texels 8bit|8e-3|0.01"
  "llvmpipe-lod|--lod llvmpipe --texels 8bit|8e-3|0.01"
  "vulkan-lod|--lod vulkan --texels 8bit|2e-3|0.01"
  "vulkan-lod-float|--lod vulkan --texels float|5e-4|0.05"
)
status=0
table="| variant | bound | max abs | mean abs | > 5e-4 | > 2e-3 | > 4e-3 | > 8e-3 | verdict |
| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for v in "${variants[@]}"; do
  IFS='|' read -r name options fail failpercent <<<"$v"
  # shellcheck disable=SC2086
  LIBGL_ALWAYS_SOFTWARE=1 "$peer" --frame "$work/frame" $options --frames 1 --warmup 0 \
    --image "$work/$name.exr" | tee -a "$work/peer.jsonl"
  log="$work/$name.validate.txt"
  if "$oitref" validate --scene "$work/frame/scene.gltf" --image "$work/$name.exr" \
      --fail "$fail" --failpercent "$failpercent" --out "$work/$name.validate" >"$log" 2>&1; then
    verdict=pass
  else
    verdict=FAIL
    status=3
  fi
  # A validate that failed before its table (bad input) has no row: FAIL, and its log says why.
  row=$(grep -E "^$name\.exr " "$log" || echo "$name - - -")
  max=$(awk '{print $3}' <<<"$row")
  mean=$(awk '{print $4}' <<<"$row")
  counts=""
  for t in 5e-4 2e-3 4e-3 8e-3; do
    # compare exits 3 when pixels are over: that is the count wanted, not a failure here.
    n=$({ "$oitref" compare "$work/$name.exr" "$work/$name.validate/reference.exr" --fail "$t" \
          2>&1 || true; } | sed -nE 's/^over [^ ]+ +([0-9]+) pixels \(([0-9.]+) %\).*/\1 (\2 %)/p')
    counts+=" $n |"
  done
  table+="
| $name | $fail, $failpercent % | $max | $mean |$counts $verdict |"
done
# The explanation checked: llvmpipe's level of detail, computed in the shader, gives the image
# texture() gave.
if "$oitref" compare "$work/llvmpipe-lod.exr" "$work/texture-8bit.exr" --fail 1e-4 \
    --failpercent 0.01 >"$work/llvmpipe-lod.compare.txt" 2>&1; then
  explained="reproduces texture()'s image"
else
  explained="does NOT reproduce texture()'s image"
  status=3
fi
echo
echo "$table"
echo
echo "llvmpipe's level of detail in GLSL $explained (oitref compare --fail 1e-4 --failpercent 0.01):"
grep -E "^(max abs|over)" "$work/llvmpipe-lod.compare.txt" | head -2
echo
echo "pixels over each threshold, the reference's edge-ambiguous ones excluded;" \
  "$(sed -nE '1s/.*"peer": "([^"]*)".*/\1/p' "$work/peer.jsonl"), $(date -u +%F)"
exit "$status"
