#!/usr/bin/env bash
# CLI contract of docs/contract.md §4: outputs, exit codes, messages that name the file and the problem.
set -u
bin="$1"
out="$2"
src="$3"
probe="$4"
rm -rf "$out"
mkdir -p "$out"
fails=0
pass=0

# shellcheck source=tests/cli/check.sh
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"

check png 0 "" -- "$bin" render synthetic:marschner-lobb:24 --size 32x24 -o "$out/ml.png"
# A homogeneous box seen along z: the centre ray crosses 8 voxels of alpha 0.1 (reference step 1),
# so A = 1 - 0.9^8 and C = (1, 0.5, 0.25) * A (docs/contract.md §1), whatever the step.
cat > "$out/flat.json" <<'JSON'
{"format": "tfstudio.transfer-function", "version": 1, "name": "flat", "space": "data",
 "color": [{"x": 0, "rgb": [1.0, 0.5, 0.25]}], "opacity": [{"x": 0, "alpha": 0.1}]}
JSON
check exr 0 "" -- "$bin" render synthetic:constant:4,4,8:1 --size 16x16 --projection orthographic \
  --azimuth 0 --elevation 0 --tf "$out/flat.json" --step 0.37 -o "$out/box.exr"
check tf 0 "" -- "$bin" render synthetic:marschner-lobb:24 --size 32x32 --tf "$src/resources/presets/marschner-lobb-band.json" \
  --compositing back-to-front --early-termination off --opacity-correction off --associated off \
  --jitter on --step 1.3 --reference-step 0.5 --background 0.1,0.2,0.3 --zoom 1.5 -o "$out/toggles.tif"
check btf_note 0 "--early-termination has no effect here. Unavailable in back-to-front" -- "$bin" render synthetic:marschner-lobb:16 --size 8x8 \
  --compositing back-to-front --early-termination on -o "$out/note.png"
check mip_note 0 "--shading has no effect here. Not used by MIP" -- "$bin" render synthetic:marschner-lobb:16 \
  --size 8x8 --mode mip --shading on -o "$out/mipnote.png"
check missing_volume 2 "nosuch.nrrd: no such file" -- "$bin" render "$out/nosuch.nrrd" -o "$out/x.png"
check bad_size 2 "--size" -- "$bin" render synthetic:sphere:8 --size 0x5 -o "$out/x.png"
check bad_option 2 "" -- "$bin" render synthetic:sphere:8 --compositing sideways -o "$out/x.png"
check bad_threshold 2 "--ert-threshold" -- "$bin" render synthetic:sphere:8 --ert-threshold 0 -o "$out/x.png"
check pre_integrated 0 "" -- "$bin" render synthetic:marschner-lobb:16 --size 16x16 --step 2 \
  --classification pre-integrated -o "$out/pre.png"
check pre_jitter_note 0 "--jitter has no effect here. Pre-integrated classification" -- "$bin" render synthetic:marschner-lobb:16 \
  --size 8x8 --classification pre-integrated --jitter on -o "$out/prej.png"
check bad_classification 2 "classification" -- "$bin" render synthetic:sphere:8 --classification pre \
  -o "$out/x.png"
printf '{"format": "tfstudio.transfer-function", "version": 1, "color": [], "opacity": []}' > "$out/empty.json"
# An ImageVis3D 2D TF: its gradient axis is the volume's (read after the volume), and what is
# approximated is said.
printf '64 64\n0\n1\n1\n4\n0 0\n1 0\n1 1\n0 1\n0.5 0.5 0.6 0.5\n2\n0 1 1 1 0.3\n1 1 1 1 0\n' \
  > "$out/blob.2dt"
check imagevis3d_2dt 0 "blob: swatch 0: a radial swatch, approximated by a Gaussian" -- "$bin" render \
  synthetic:marschner-lobb:16 --size 16x16 --tf "$out/blob.2dt" -o "$out/blob.png"
# Shadows (docs/contract.md §7): the flags, and a light that is not one.
check shadows 0 "" -- "$bin" render synthetic:marschner-lobb:16 --size 16x16 --shadows on \
  --light world:1,1,0 --shadow-ambient 0.2 --anisotropy 0.3 --shading on -o "$out/shadows.png"
check bad_light 2 "--light: 'camera:10': expected camera:AZ,EL" -- "$bin" render \
  synthetic:marschner-lobb:16 --size 8x8 --shadows on --light camera:10 -o "$out/x.png"
check shadows_exact 0 "" -- "$bin" render synthetic:marschner-lobb:16 --size 16x16 --shadows on \
  --shadow-mode exact --light camera:-40,30 -o "$out/shadows-exact.png"
check bad_shadow_mode 2 "--shadow-mode" -- "$bin" render synthetic:marschner-lobb:16 --size 8x8 \
  --shadows on --shadow-mode fast -o "$out/x.png"
check shadows_mip_note 0 "--light has no effect here" -- "$bin" render synthetic:marschner-lobb:16 \
  --size 8x8 --mode mip --shadows on --light camera:30,0 -o "$out/shadows-mip.png"
check bad_tf 2 "empty.json: color: expected at least one point" -- "$bin" render synthetic:sphere:8 \
  --tf "$out/empty.json" -o "$out/x.png"
check raw_missing_type 2 "needs both" -- "$bin" render "$out/empty.json" --raw-dims 2,2,2 -o "$out/x.png"
check no_gl 3 "OpenGL" -- env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$bin" render \
  synthetic:sphere:8 --size 8x8 -o "$out/x.png"
check info 0 "" -- "$bin" info
# Shading and MIP from the command line (docs/contract.md §4), named views.
ml="synthetic:marschner-lobb:24"
band="$src/resources/presets/marschner-lobb-band.json"
check shaded 0 "" -- "$bin" render "$ml" --tf "$band" --size 24x24 --shading on --ambient 0.1 \
  --diffuse 0.8 --specular 0.6 --shininess 8 -o "$out/shaded.exr"
check unshaded 0 "" -- "$bin" render "$ml" --tf "$band" --size 24x24 -o "$out/unshaded.exr"
check ambient_only 0 "" -- "$bin" render "$ml" --tf "$band" --size 24x24 --shading on --ambient 1 \
  --diffuse 0 --specular 0 -o "$out/ambient_only.exr"
check mip 0 "" -- "$bin" render "$ml" --size 24x24 --mode mip -o "$out/mip.exr"
check view 0 "" -- "$bin" render "$ml" --tf "$band" --size 24x24 --view left --azimuth 10 \
  -o "$out/view_left.exr"
check angles 0 "" -- "$bin" render "$ml" --tf "$band" --size 24x24 --azimuth 90 --elevation 0 \
  -o "$out/angles_left.exr"
# A preset made with shading (Slicer's CT-Bone) renders shaded unless --shading off says not.
bone="$src/resources/presets/slicer-ct-bone.json"
check preset_shaded 0 "" -- "$bin" render synthetic:marschner-lobb:24 --tf "$bone" --size 24x24 \
  -o "$out/preset_shaded.exr"
check preset_unshaded 0 "" -- "$bin" render synthetic:marschner-lobb:24 --tf "$bone" --size 24x24 \
  --shading off -o "$out/preset_unshaded.exr"
check preset_ambient_1 0 "" -- "$bin" render synthetic:marschner-lobb:24 --tf "$bone" --size 24x24 \
  --ambient 1 --diffuse 0 --specular 0 -o "$out/preset_ambient_1.exr"
check bad_shininess 2 "--shininess" -- "$bin" render "$ml" --shininess 0 -o "$out/x.png"
check bad_ambient 2 "--ambient" -- "$bin" render "$ml" --ambient -1 -o "$out/x.png"
check bad_view 2 "" -- "$bin" render "$ml" --view front -o "$out/x.png"
check bad_mode 2 "" -- "$bin" render "$ml" --mode average -o "$out/x.png"

[ -f "$out/x.png" ] && { echo "FAIL: a failed render left $out/x.png"; fails=$((fails + 1)); }
# The EXR is 32-bit float RGBA and holds the closed form at the centre pixel.
read -r w h nc fmt r g b a < <("$probe" "$out/box.exr" 8 8) || { echo "FAIL: cannot read box.exr"; fails=$((fails + 1)); }
if python3 -c "
import sys
A = 1 - 0.9 ** 8
want = (1.0 * A, 0.5 * A, 0.25 * A, A)
got = tuple(float(v) for v in sys.argv[3:7])
ok = sys.argv[1] == '4' and sys.argv[2] == 'float' and all(abs(x - y) < 1e-4 for x, y in zip(got, want))
print(('ok  ' if ok else 'FAIL') + ' box.exr: %s channels of %s, centre %s, closed form %s' % (sys.argv[1], sys.argv[2], got, want))
sys.exit(0 if ok else 1)
" "${nc:-0}" "${fmt:-none}" "${r:-0}" "${g:-0}" "${b:-0}" "${a:-0}"; then
  pass=$((pass + 1))
else
  fails=$((fails + 1))
fi
# same A B: the centre pixels of two EXRs agree within 1e-6; differ A B: they do not.
pixel() { "$probe" "$1" 12 12 | cut -d' ' -f5-; }
compare_pixels() {  # compare_pixels same|differ NAME A B
  local want="$1" name="$2" a b
  a=$(pixel "$3") b=$(pixel "$4")
  if python3 -c "
import sys
a = [float(v) for v in sys.argv[2].split()]
b = [float(v) for v in sys.argv[3].split()]
same = len(a) == 4 and len(b) == 4 and max(abs(x - y) for x, y in zip(a, b)) < 1e-6
sys.exit(0 if same == (sys.argv[1] == 'same') else 1)
" "$want" "$a" "$b"; then
    echo "ok   $name: $a | $b"; pass=$((pass + 1))
  else
    echo "FAIL $name: $a | $b (expected $want)"; fails=$((fails + 1))
  fi
}
compare_pixels differ shading_changes_the_image "$out/shaded.exr" "$out/unshaded.exr"
compare_pixels same ambient_1_is_unshaded "$out/ambient_only.exr" "$out/unshaded.exr"
compare_pixels differ mip_is_not_composite "$out/mip.exr" "$out/unshaded.exr"
compare_pixels differ preset_brings_its_shading "$out/preset_shaded.exr" "$out/preset_unshaded.exr"
compare_pixels same given_terms_override_the_preset "$out/preset_ambient_1.exr" "$out/preset_unshaded.exr"
compare_pixels same view_overrides_azimuth "$out/view_left.exr" "$out/angles_left.exr"
# Scene files (docs/contract.md §5): a scene renders what the same flags render, and flags given beside
# --scene override its values.
cat > "$out/view.scene.json" <<EOF
{"format": "tfstudio.scene", "version": 1, "volume": {"path": "synthetic:marschner-lobb:24"},
 "transferFunction": $(cat "$band"),
 "render": {"step": 0.7, "shading": {"enabled": true, "ambient": 0.2}, "background": [0.1, 0.2, 0.3]},
 "camera": {"azimuth": 15, "elevation": -10, "zoom": 1.2}, "image": {"width": 24, "height": 20}}
EOF
check scene 0 "" -- "$bin" render --scene "$out/view.scene.json" -o "$out/scene.exr"
check scene_flags 0 "" -- "$bin" render synthetic:marschner-lobb:24 --tf "$band" --step 0.7 --shading on \
  --ambient 0.2 --background 0.1,0.2,0.3 --azimuth 15 --elevation -10 --zoom 1.2 --size 24x20 -o "$out/scene_flags.exr"
check scene_override 0 "" -- "$bin" render --scene "$out/view.scene.json" --azimuth 40 --shading off \
  --size 24x24 -o "$out/scene_override.exr"
check scene_override_flags 0 "" -- "$bin" render synthetic:marschner-lobb:24 --tf "$band" --step 0.7 \
  --background 0.1,0.2,0.3 --azimuth 40 --elevation -10 --zoom 1.2 --size 24x24 -o "$out/scene_override_flags.exr"
echo '{"format": "tfstudio.scene", "version": 1, "render": {"step": "fine"}}' > "$out/bad.scene.json"
check bad_scene 2 "bad.scene.json: render.step: expected a number" -- "$bin" render synthetic:sphere:8 \
  --scene "$out/bad.scene.json" -o "$out/x.png"
check crop_beyond 2 "x1 = 30 lies beyond the volume's 24 voxels" -- "$bin" render "$ml" --crop 0,30,0,24,0,24 \
  -o "$out/x.png"
check bad_crop 2 "--crop" -- "$bin" render "$ml" --crop 5,2,0,24,0,24 -o "$out/x.png"
check no_volume 2 "VOLUME is required" -- "$bin" render -o "$out/x.png"
same_image scene_is_its_flags "$out/scene.exr" "$out/scene_flags.exr"
same_image flags_override_the_scene "$out/scene_override.exr" "$out/scene_override_flags.exr"
# Hostile input: a FIFO is refused at once (never blocked on), a data file outside the header's
# folder is refused unless allowed, a step below the volume's minimum is refused.
rm -f "$out/pipe.nrrd" && mkfifo "$out/pipe.nrrd"
check fifo_volume 2 "is a FIFO" -- timeout 20 "$bin" render "$out/pipe.nrrd" -o "$out/x.png"
check fifo_tf 2 "is a FIFO" -- timeout 20 "$bin" render "$ml" --tf "$out/pipe.nrrd" -o "$out/x.png"
mkdir -p "$out/scan"
printf '\007\007\007\007\007\007\007\007' > "$out/secret.raw"
printf 'NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: ../secret.raw\n\n' > "$out/scan/up.nhdr"
check outside_data 2 "outside the header's folder" -- "$bin" render "$out/scan/up.nhdr" --size 8x8 -o "$out/x.png"
check outside_data_allowed 0 "" -- "$bin" render "$out/scan/up.nhdr" --allow-outside-data --size 8x8 -o "$out/x.png"
check output_folder_missing 2 "does not exist" -- "$bin" render "$ml" --size 8x8 -o "$out/no/such/folder/x.png"
check background_range 2 "expected a number in \[0, 1\]" -- "$bin" render "$ml" --background 1e300,0,0 -o "$out/x.png"
check background_two 2 "expected a number in \[0, 1\]" -- "$bin" render "$ml" --background 2,2,2 -o "$out/x.png"
check empty_tf 2 "an empty path" -- "$bin" render "$ml" --tf '' -o "$out/x.png"
# --tf names a preset by the name the browser shows or by its file stem, the same TF as its file.
check tf_by_file 0 "" -- "$bin" render "$ml" --size 16x16 --tf "$src/resources/presets/ct-bone.json" -o "$out/tf-file.png"
check tf_by_name 0 "" -- "$bin" render "$ml" --size 16x16 --tf "CT bone" -o "$out/tf-name.png"
check tf_by_stem 0 "" -- "$bin" render "$ml" --size 16x16 --tf ct-bone -o "$out/tf-stem.png"
if cmp -s "$out/tf-file.png" "$out/tf-name.png" && cmp -s "$out/tf-file.png" "$out/tf-stem.png"; then
  echo "ok   --tf NAME and --tf STEM render what --tf FILE renders"; pass=$((pass + 1))
else
  echo "FAIL --tf NAME or STEM renders another picture than the file"; fails=$((fails + 1))
fi
check tf_near 2 'near: "CT skin + bone" (ct-skin-bone)' -- "$bin" render "$ml" --tf "skin bone" -o "$out/x.png"
check tf_missing_file 2 "no-such.json" -- "$bin" render "$ml" --tf "$out/no-such.json" -o "$out/x.png"
mkdir -p "$out/config/tfstudio/presets"
sed 's/"name": "flat"/"name": "My flat"/' "$out/flat.json" > "$out/config/tfstudio/presets/my-flat.json"
check presets 0 "" -- env XDG_CONFIG_HOME="$out/config" "$bin" presets
if grep -q "^CT skin + bone  *ct-skin-bone  *built-in" "$out/presets.stdout" &&
  grep -q "^My flat  *my-flat  *$out/config/tfstudio/presets/my-flat.json" "$out/presets.stdout"; then
  echo "ok   presets lists name, stem and source"; pass=$((pass + 1))
else
  echo "FAIL presets"; cat "$out/presets.stdout"; fails=$((fails + 1))
fi
check tf_user_stem 0 "" -- env XDG_CONFIG_HOME="$out/config" "$bin" render "$ml" --size 8x8 --tf my-flat -o "$out/x.png"
check bench_json 0 "" -- "$bin" bench "$ml" --size 16x16 --frames 2 --warmup 0 --json "$out/bench.json"
if grep -q '"median_ms"' "$out/bench.json" && grep -q '"gpu_median_ms"' "$out/bench.json" &&
  grep -q '"samples_skipped"' "$out/bench.json" && grep -q '"rays_terminated_early"' "$out/bench.json" &&
  grep -q '"earlyTermination"' "$out/bench.json" && grep -q '"renderer"' "$out/bench.json"; then
  echo "ok   bench.json has the figures and the settings"; pass=$((pass + 1))
else
  echo "FAIL bench.json lacks a figure or the settings"; cat "$out/bench.json"; fails=$((fails + 1))
fi
check bench_ceiling 0 "" -- "$bin" bench "$ml" --size 16x16 --frames 2 --warmup 0 --skipping off \
  --early-termination off --ceiling --json "$out/ceiling.json"
if grep -q "efficiency" "$out/bench_ceiling.stdout" && grep -q '"ceiling_median_ms"' "$out/ceiling.json" &&
  grep -q '"ceiling_gpu_median_ms"' "$out/ceiling.json" && grep -q '"gpu_efficiency"' "$out/ceiling.json"; then
  echo "ok   bench --ceiling prints the ceiling and the efficiency"; pass=$((pass + 1))
else
  echo "FAIL bench --ceiling"; cat "$out/bench_ceiling.stdout"; fails=$((fails + 1))
fi
check bench_frames 2 "--frames: expected an integer in \[1, " -- "$bin" bench "$ml" --frames -5 --size 8x8
check bench_nan 2 "--azimuth-step: expected a number in" -- "$bin" bench "$ml" --azimuth-step nan --size 8x8
check output_format_unknown 2 "cannot write this image format" -- "$bin" render "$ml" --size 8x8 -o "$out/x.xyz"
check output_without_alpha 0 "" -- "$bin" render "$ml" --size 8x8 -o "$out/x.hdr"
check tiny_step 2 "below the smallest step" -- "$bin" render "$ml" --step 1e-7 --size 8x8 -o "$out/x.png"
# tfstudio probe: the pixel of its table is the rendered pixel (X right, Y down, as in the file).
probe_args=(synthetic:marschner-lobb:24 --tf "$src/resources/presets/marschner-lobb-band.json" --size 30x20
  --azimuth 40 --elevation -15 --compositing back-to-front --step 0.8)
check probe_render 0 "" -- "$bin" render "${probe_args[@]}" -o "$out/probed.exr"
check probe 0 "" -- "$bin" probe "${probe_args[@]}" --pixel 17,6 --csv "$out/probe.csv"
check probe_bad_pixel 2 "--pixel 30,0: expected X,Y inside the 30x20 image" -- "$bin" probe "${probe_args[@]}" --pixel 30,0
check probe_bad_csv 2 "does not exist" -- "$bin" probe "${probe_args[@]}" --pixel 1,1 --csv "$out/no/such/p.csv"
read -r _ _ _ _ pr pg pb pa < <("$probe" "$out/probed.exr" 17 6) || true
csv_pixel=$(grep '^# pixel ' "$out/probe.csv" | cut -d' ' -f3 | tr ',' ' ')
if [ "$(head -1 "$out/probe.csv" | cut -d, -f1-7)" = "t,value,alpha,r,g,b,contribution_r" ] &&
  awk -v a="${pr:-x} ${pg:-x} ${pb:-x} ${pa:-x}" -v b="$csv_pixel" 'BEGIN {
    n = split(a, x, " "); m = split(b, y, " "); if (n != 4 || m != 4) exit 1
    for (i = 1; i <= 4; i++) { d = x[i] - y[i]; if (d < 0) d = -d; if (d > 1e-4) exit 1 } }'; then
  echo "ok   probe pixel = rendered pixel ($csv_pixel)"; pass=$((pass + 1))
else
  echo "FAIL probe pixel '$csv_pixel' vs rendered '${pr:-?} ${pg:-?} ${pb:-?} ${pa:-?}'"; fails=$((fails + 1))
fi
if grep -q "pixel (GPU, read back)" "$out/probe.stdout" && grep -q "^integral (step 0.01" "$out/probe.stdout"; then
  echo "ok   probe prints the GPU's pixel and the fine integral"; pass=$((pass + 1))
else
  echo "FAIL probe output lacks the GPU pixel or the integral"; cat "$out/probe.stdout"; fails=$((fails + 1))
fi
# tfstudio slice (docs/contract.md §9): one pixel per in-plane voxel; bad planes, indices and looks refused.
check slice_axial 0 "" -- "$bin" slice synthetic:constant:5,3,4:7 --plane axial --index 2 -o "$out/slice.png"
read -r w h _ < <("$probe" "$out/slice.png" 0 0) || true
if [ "${w:-}" = 5 ] && [ "${h:-}" = 4 ]; then
  echo "ok   slice.png: 5x4, one pixel per voxel of the x-z plane"; pass=$((pass + 1))
else
  echo "FAIL slice.png: ${w:-?}x${h:-?}, expected 5x4"; fails=$((fails + 1))
fi
check slice_tf 0 "" -- "$bin" slice synthetic:marschner-lobb:16 --plane sagittal --tf "$out/flat.json" \
  --background 0,0,1 -o "$out/slice-tf.exr"
read -r _ _ _ _ sr sg sb sa < <("$probe" "$out/slice-tf.exr" 3 3) || true
if python3 -c "import sys; r,g,b,a=map(float,sys.argv[1:]); sys.exit(not (abs(r-0.1)<1e-6 and abs(g-0.05)<1e-6 and abs(b-0.925)<1e-6 and a==1))" \
  "${sr:-9}" "${sg:-9}" "${sb:-9}" "${sa:-9}"; then
  echo "ok   slice through flat.json: alpha 0.1 of (1, 0.5, 0.25) over blue"; pass=$((pass + 1))
else
  echo "FAIL slice through flat.json: $sr $sg $sb $sa"; fails=$((fails + 1))
fi
check slice_bad_plane 2 "--plane: 'transverse': expected axial, coronal or sagittal" -- "$bin" slice \
  synthetic:sphere:8 --plane transverse -o "$out/x.png"
check slice_bad_index 2 "--index 8: the coronal plane of synthetic:sphere:8 has 8 slices (0..7)" -- "$bin" slice \
  synthetic:sphere:8 --plane coronal --index 8 -o "$out/x.png"
check slice_two_looks 2 "--window and --tf: give one" -- "$bin" slice synthetic:sphere:8 --plane axial \
  --window 0,1 --tf "$out/flat.json" -o "$out/x.png"
check slice_bad_window 2 "the width must be above 0" -- "$bin" slice synthetic:sphere:8 --plane axial \
  --window 0,0 -o "$out/x.png"
# Label maps (docs/contract.md §9): the box seen along z, its front half (z < 20) label 1 in Slicer's
# table at (51, 102, 204) and m = 1, its back half label 2 hidden: A = 1 - 0.9^20, C = colour * A
# (at a step whose samples avoid the boundary at z = 20, which a sample's nearest voxel decides).
python3 - "$out" <<'PY'
import sys
out = sys.argv[1]
header = b"NRRD0004\ntype: uint8\ndimension: 3\nsizes: 8 8 40\nencoding: raw\n\n"
ids = bytes((1 if z < 20 else 2) for z in range(40) for y in range(8) for x in range(8))
open(out + "/seg.nrrd", "wb").write(header + ids)
open(out + "/seg.ctbl", "w").write("# id name R G B A\n0 Background 0 0 0 0\n1 front 51 102 204 255\n2 back 255 0 0 0\n")
open(out + "/seg.label", "w").write('    1  51 102 204  1 1 1 "front half"\n    2 255 0 0  1 0 1 "back half"\n')
PY
for table in seg.ctbl seg.label; do
  check "labels_${table#seg.}" 0 "" -- "$bin" render synthetic:constant:8,8,40:1 --size 16x16 \
    --projection orthographic --azimuth 0 --elevation 0 --tf "$out/flat.json" --step 0.25 \
    --labels "$out/seg.nrrd" --label-table "$out/$table" -o "$out/labels.exr"
  read -r _ _ _ _ lr lg lb la < <("$probe" "$out/labels.exr" 8 8) || true
  if python3 -c "import sys; r,g,b,a=map(float,sys.argv[1:]); A=1-0.9**20; sys.exit(not (abs(a-A)<2e-6 and abs(r-0.2*A)<2e-6 and abs(g-0.4*A)<2e-6 and abs(b-0.8*A)<2e-6))" \
    "${lr:-9}" "${lg:-9}" "${lb:-9}" "${la:-9}"; then
    ok "labels through $table: the front half in its colour, the back half hidden"
  else
    fail "labels through $table: $lr $lg $lb $la"
  fi
done
# A scene carries the labels: its map and table by paths beside it, the mode by name.
cat > "$out/labels.scene.json" <<'JSON'
{"format": "tfstudio.scene", "version": 1,
 "volume": {"path": "synthetic:constant:8,8,40:1",
            "labels": {"path": "seg.nrrd", "table": "seg.ctbl", "mode": "mask"}},
 "camera": {"projection": "orthographic", "azimuth": 0, "elevation": 0},
 "image": {"width": 16, "height": 16}, "render": {"step": 0.5}}
JSON
check labels_scene 0 "" -- "$bin" render --scene "$out/labels.scene.json" --tf "$out/flat.json" -o "$out/labels-scene.exr"
read -r _ _ _ _ _ _ _ la < <("$probe" "$out/labels-scene.exr" 8 8) || true
if python3 -c "import sys; sys.exit(not abs(float(sys.argv[1]) - (1 - 0.9**20)) < 2e-6)" "${la:-9}"; then
  ok "a scene's volume.labels: the front half shown, the back half hidden"
else
  fail "a scene's volume.labels: alpha ${la:-?}"
fi
check labels_off 0 "" -- "$bin" render synthetic:constant:8,8,40:1 --size 16x16 --projection orthographic \
  --azimuth 0 --elevation 0 --tf "$out/flat.json" --labels "$out/seg.nrrd" --label-mode off -o "$out/labels-off.exr"
read -r _ _ _ _ _ _ _ la < <("$probe" "$out/labels-off.exr" 8 8) || true
if python3 -c "import sys; sys.exit(not abs(float(sys.argv[1]) - (1 - 0.9**40)) < 2e-6)" "${la:-9}"; then
  ok "--label-mode off: the TF alone"
else
  fail "--label-mode off: alpha ${la:-?}"
fi
check labels_grid 2 "seg.nrrd: the label map is 8x8x40 voxels but the volume synthetic:constant:8,8,41:1 is 8x8x41" -- \
  "$bin" render synthetic:constant:8,8,41:1 --labels "$out/seg.nrrd" -o "$out/x.png"
check labels_float 2 "holds 0.5; a label map holds integer ids" -- "$bin" render synthetic:constant:8,8,40:1 \
  --labels synthetic:constant:8,8,40:0.5 -o "$out/x.png"
printf '1 front 51 102\n' > "$out/bad.ctbl"
check labels_bad_table 2 "bad.ctbl: line 1: expected id name R G B A" -- "$bin" render synthetic:constant:8,8,40:1 \
  --labels "$out/seg.nrrd" --label-table "$out/bad.ctbl" -o "$out/x.png"
check labels_no_map 2 "--label-table: needs a label map (--labels FILE)" -- "$bin" render synthetic:sphere:8 \
  --label-table "$out/seg.ctbl" -o "$out/x.png"
check labels_paraview 0 "note: the label map is not carried" -- "$bin" export-paraview synthetic:constant:8,8,40:1 \
  --labels "$out/seg.nrrd" -o "$out/labels-pv.py"
if grep -q "^LABELS_NOT_CARRIED = '.*seg.nrrd'" "$out/labels-pv.py"; then
  ok "export-paraview names the label map it does not carry"
else
  fail "export-paraview: the script does not name the label map"
fi
# A slice shows a label's fill over the window and its outline: slice 5 of the coronal plane lies
# in the front half (fill: half of (0.2, 0.4, 0.8) over the grey of a flat window), slice 19 at the
# boundary (every pixel has a neighbour of another label only across the slice, so no outline).
check slice_labels 0 "" -- "$bin" slice synthetic:constant:8,8,40:1 --plane coronal --index 5 \
  --window 1,2 --labels "$out/seg.nrrd" --label-table "$out/seg.ctbl" -o "$out/slice-labels.exr"
read -r _ _ _ _ sr sg sb _ < <("$probe" "$out/slice-labels.exr" 3 3) || true
if python3 -c "import sys; r,g,b=map(float,sys.argv[1:]); sys.exit(not (abs(r-0.35)<1e-6 and abs(g-0.45)<1e-6 and abs(b-0.65)<1e-6))" \
  "${sr:-9}" "${sg:-9}" "${sb:-9}"; then
  ok "slice with labels: half the label's colour over the window's grey"
else
  fail "slice with labels: $sr $sg $sb"
fi
# --label-fill (Slicer's fill opacity): a quarter of the label's colour over the grey; with no fill
# and no outline the slice is the window's grey alone.
check slice_label_fill 0 "" -- "$bin" slice synthetic:constant:8,8,40:1 --plane coronal --index 5 \
  --window 1,2 --labels "$out/seg.nrrd" --label-table "$out/seg.ctbl" --label-fill 0.25 -o "$out/slice-fill.exr"
read -r _ _ _ _ sr sg sb _ < <("$probe" "$out/slice-fill.exr" 3 3) || true
if python3 -c "import sys; r,g,b=map(float,sys.argv[1:]); sys.exit(not (abs(r-0.425)<1e-6 and abs(g-0.475)<1e-6 and abs(b-0.575)<1e-6))" \
  "${sr:-9}" "${sg:-9}" "${sb:-9}"; then
  ok "--label-fill 0.25: a quarter of the label's colour over the grey"
else
  fail "--label-fill 0.25: $sr $sg $sb"
fi
check slice_label_none 0 "" -- "$bin" slice synthetic:constant:8,8,40:1 --plane coronal --index 5 \
  --window 1,2 --labels "$out/seg.nrrd" --label-fill 0 --label-outline off -o "$out/slice-none.exr"
read -r _ _ _ _ sr sg sb _ < <("$probe" "$out/slice-none.exr" 3 3) || true
if python3 -c "import sys; sys.exit(not all(abs(float(v) - 0.5) < 1e-6 for v in sys.argv[1:]))" "${sr:-9}" "${sg:-9}" "${sb:-9}"; then
  ok "--label-fill 0 --label-outline off: the grey alone"
else
  fail "--label-fill 0 --label-outline off: $sr $sg $sb"
fi
check bad_label_fill 2 "--label-fill" -- "$bin" slice synthetic:constant:8,8,40:1 --plane coronal \
  --labels "$out/seg.nrrd" --label-fill 2 -o "$out/x.png"
# The PNG is 8-bit RGBA of the asked size.
read -r w h nc fmt _ < <("$probe" "$out/ml.png" 0 0) || true
if [ "${w:-}" = 32 ] && [ "${h:-}" = 24 ] && [ "${nc:-}" = 4 ] && [ "${fmt:-}" = uint8 ]; then
  echo "ok   ml.png: 32x24 RGBA uint8"; pass=$((pass + 1))
else
  echo "FAIL ml.png: ${w:-?}x${h:-?}, ${nc:-?} channels of ${fmt:-?}"; fails=$((fails + 1))
fi
# --spacing (docs/contract.md §4) over a volume's own: the box of 8 voxels along z at 3 mm each is
# 24 mm thick, so the centre ray's A = 1 - 0.9^24 (the reference step is one smallest voxel, 1 mm).
check spacing 0 "spacing 1 x 1 x 3 mm as given (--spacing)" -- "$bin" render synthetic:constant:4,4,8:1 \
  --spacing 1,1,3 --size 16x16 --projection orthographic --azimuth 0 --elevation 0 --tf "$out/flat.json" \
  -o "$out/spaced.exr"
a=$("$probe" "$out/spaced.exr" 8 8 | cut -d' ' -f8)
if python3 -c "import sys; sys.exit(not abs(float(sys.argv[1]) - (1 - 0.9 ** 24)) < 2e-3)" "${a:-nan}"; then
  ok "--spacing 1,1,3: A = ${a} = 1 - 0.9^24 through 24 mm"
else
  echo "FAIL --spacing 1,1,3: A = ${a:-?}, expected $(python3 -c 'print(1 - 0.9 ** 24)')"; fails=$((fails + 1))
fi
check bad_spacing 2 "--spacing: '1,0,1'" -- "$bin" render synthetic:sphere:8 --spacing 1,0,1 -o "$out/x.png"
check bad_spacing_count 2 "--spacing" -- "$bin" probe synthetic:sphere:8 --spacing 1,1 --pixel 1,1
check spacing_slice 0 "as given (--spacing)" -- "$bin" slice synthetic:constant:5,3,4:7 --spacing 0.5,0.5,2 \
  --plane axial --index 1 -o "$out/slice-spaced.png"
# --tf-range preset (ParaView's "use preset range"): a map's points at its file's values; a TF that is
# no stretched ParaView map is used as it is, with a note; anything but data|preset is refused.
cat > "$out/pv-ct.json" <<'JSON'
[{"Name": "pv", "RGBPoints": [-200, 0, 0, 0, 600, 1, 1, 1], "Points": [-200, 0, 0.5, 0, 600, 0.8, 0.5, 0]}]
JSON
check tf_range_preset 0 "" -- "$bin" render synthetic:sphere:8 --size 8x8 --tf "$out/pv-ct.json" --tf-range preset \
  -o "$out/pv.png"
check tf_range_note 0 "--tf-range preset: $out/flat.json is not a ParaView map" -- "$bin" render synthetic:sphere:8 \
  --size 8x8 --tf "$out/flat.json" --tf-range preset -o "$out/pv2.png"
check bad_tf_range 2 "--tf-range" -- "$bin" render synthetic:sphere:8 --tf-range sideways -o "$out/x.png"
# The 2D preset that leaves the head rest out (docs/contract.md §6; docs/guide.md): seen from behind, the
# head rest stands left and right of the skull. CT bone (1D) draws it (alpha > 0.4 there); the
# rectangle over bone's values at low gradients does not (0), and keeps the skull (> 0.9).
head="${TFS_SAMPLES_DIR:-$HOME/.cache/tfstudio/samples}/cranium/main.plist"
if [ -f "$head" ]; then
  "$bin" render "$head" --tf ct-bone --size 60x60 --view posterior -o "$out/rest-1d.exr" > /dev/null 2>&1
  "$bin" render "$head" --tf ct-bone-2d --size 60x60 --view posterior -o "$out/rest-2d.exr" > /dev/null 2>&1
  alpha() { "$probe" "$1" "$2" 30 | cut -d' ' -f8; }
  if python3 -c "import sys; a = [float(x) for x in sys.argv[1:]]; sys.exit(not (min(a[0:2]) > 0.4 and max(a[2:4]) == 0 and a[4] > 0.9))" \
    "$(alpha "$out/rest-1d.exr" 15)" "$(alpha "$out/rest-1d.exr" 45)" "$(alpha "$out/rest-2d.exr" 15)" \
    "$(alpha "$out/rest-2d.exr" 45)" "$(alpha "$out/rest-2d.exr" 30)"; then
    echo "ok   ct-bone-2d leaves the head rest out and keeps the skull"; pass=$((pass + 1))
  else
    echo "FAIL ct-bone-2d: head rest alpha 1D $(alpha "$out/rest-1d.exr" 15) $(alpha "$out/rest-1d.exr" 45)," \
      "2D $(alpha "$out/rest-2d.exr" 15) $(alpha "$out/rest-2d.exr" 45), skull $(alpha "$out/rest-2d.exr" 30)"
    fails=$((fails + 1))
  fi
else
  echo "skip ct-bone-2d: no head CT sample ($head)"
fi
# Channels (docs/contract.md §11): a synthetic three-channel stack, each mix, the flags' errors,
# and a scene's volume.channels equal to the flags that say the same.
check channels 0 "" -- "$bin" render synthetic:cells:24:3 --size 24x24 -o "$out/cells.exr"
if grep -q "channels: 3 of 3, mix physical" "$out/channels.stdout"; then
  ok channels_listed
else
  fail "channels: stdout lacks the channel list"
fi
check channels_additive 0 "" -- "$bin" render synthetic:cells:24:3 --size 24x24 --mix additive \
  --channel 2 --channel 0=ct-bone -o "$out/cells-add.exr"
check channels_max 0 "" -- "$bin" render synthetic:cells:24:2 --size 24x24 --mix max -o "$out/cells-max.png"
check channel_range 2 "--channel 3: expected a channel number 0 to 2" -- "$bin" render \
  synthetic:cells:16:3 --channel 3 -o "$out/x.png"
check channel_visible_bad 2 "--channel-visible 0=maybe: expected K=on|off" -- "$bin" render \
  synthetic:cells:16:2 --channel-visible 0=maybe -o "$out/x.png"
check channel_file 2 "flat.json" -- "$bin" render synthetic:cells:16:2 --channel "$out/flat.json" \
  -o "$out/x.png"
check channel_joined 0 "" -- "$bin" render synthetic:cells:16:2 --size 16x16 --channel 0 \
  --channel synthetic:sphere:12 -o "$out/joined.png"
check channel_joined_mix 2 "mixes physically only" -- "$bin" render synthetic:cells:16:2 --size 16x16 \
  --channel synthetic:sphere:12 --mix additive -o "$out/x.png"
check channel_probe 2 "tfstudio probe: shows one channel" -- "$bin" probe synthetic:cells:16:2 --pixel 4,4 \
  --size 8x8 --mix additive
check channel_probe_mix 0 "" -- "$bin" probe synthetic:cells:16:2 --pixel 4,4 --size 8x8 --no-table
if grep -q "physical mix of 2 channels" "$out/channel_probe_mix.stdout"; then
  ok channel_probe_mix_says_so
else
  fail "channel_probe_mix: stdout lacks the mix line"
fi
check channel_probe_one 0 "" -- "$bin" probe synthetic:cells:16:2 --channel 1 --pixel 4,4 --size 8x8
cat > "$out/channels.scene.json" <<'JSON'
{"format": "tfstudio.scene", "version": 1,
 "volume": {"path": "synthetic:cells:24:3", "channels": [
   {"source": 2, "visible": true, "name": "filaments"},
   {"source": 0, "visible": false},
   {"source": 1, "transferFunction": {"name": "flat", "space": "data",
     "color": [{"x": 0, "rgb": [1.0, 0.5, 0.25]}], "opacity": [{"x": 0, "alpha": 0.1}]}}]},
 "render": {"mix": "additive"}, "image": {"width": 24, "height": 24}}
JSON
check channels_scene 0 "" -- "$bin" render --scene "$out/channels.scene.json" -o "$out/channels-scene.exr"
check channels_flags 0 "" -- "$bin" render synthetic:cells:24:3 --size 24x24 --mix additive \
  --channel 2 --channel 0 --channel "1=$out/flat.json" --channel-visible 1=off -o "$out/channels-flags.exr"
same_image channels_scene_is_its_flags "$out/channels-scene.exr" "$out/channels-flags.exr"
# OME-Zarr (docs/contract.md §12): `convert` with each compressor, and the store renders exactly
# as the volume it came from; a multi-channel stack keeps its channels; bad targets are refused.
check zarr_source 0 "" -- "$bin" render synthetic:marschner-lobb:40 --size 32x32 -o "$out/zarr-source.exr"
for codec in blosc-zstd blosc-lz4 zlib none; do
  check "zarr_convert_$codec" 0 "" -- "$bin" convert synthetic:marschner-lobb:40 --chunk 16 \
    --compressor "$codec" -o "$out/ml-$codec.ome.zarr"
  check "zarr_render_$codec" 0 "" -- "$bin" render "$out/ml-$codec.ome.zarr" --size 32x32 \
    --lod full -o "$out/zarr-$codec.exr"
  same_image "zarr_${codec}_is_its_source" "$out/zarr-source.exr" "$out/zarr-$codec.exr"
done
if grep -q "3 levels: 40x40x40 20x20x20 10x10x10" "$out/zarr_convert_zlib.stdout"; then
  ok zarr_convert_lists_its_levels
else
  fail "zarr_convert: stdout lacks the levels"; cat "$out/zarr_convert_zlib.stdout"
fi
# Streamed in bricks at --lod full, a store renders as it does read whole, whatever its
# compressor, dtype, byte order, chunk order or key separator (stores written by Python's zarr).
if /usr/bin/python3 "$src/tests/support/write_zarr_stores.py" "$out/stores" > /dev/null 2>&1; then
  for s in blosc-lz4 blosc-bitshuffle gzip zstd none dtype-be-u2 dtype-le-i2 dtype-be-f4 dtype-u1 \
    order-f nested missing; do
    check "zarr_whole_$s" 0 "" -- "$bin" render "$out/stores/$s" --stream off --size 24x24 \
      -o "$out/whole-$s.exr"
    check "zarr_streamed_$s" 0 "" -- "$bin" render "$out/stores/$s" --lod full --size 24x24 \
      -o "$out/streamed-$s.exr"
    same_image "zarr_streamed_${s}_is_whole" "$out/whole-$s.exr" "$out/streamed-$s.exr"
  done
else
  fail "zarr: python3-zarr could not write the test stores (scripts/setup installs it)"
fi
check zarr_lod 0 "" -- "$bin" render "$out/ml-zlib.ome.zarr" --size 24x24 --lod-pixels 4 -o "$out/zarr-lod.png"
if grep -q "streamed: .* converged" "$out/zarr_lod.stdout"; then
  ok zarr_lod_converges
else
  fail "zarr_lod: stdout lacks the streamed line"; cat "$out/zarr_lod.stdout"
fi
check zarr_no_wait 0 "" -- "$bin" render "$out/ml-zlib.ome.zarr" --size 24x24 --no-wait -o "$out/zarr-nowait.png"
# One level of 8^3 bricks: its coarsest level alone needs more than half of 16 MiB of slots.
check zarr_one_level 0 "" -- "$bin" convert synthetic:marschner-lobb:256 --levels 1 --compressor none \
  -o "$out/ml-one.ome.zarr"
check zarr_small_gpu 2 "needs 512 bricks, more than half" -- "$bin" render "$out/ml-one.ome.zarr" \
  --gpu-memory 16 -o "$out/x.png"
check zarr_bad_gpu 2 "--gpu-memory" -- "$bin" render "$out/ml-zlib.ome.zarr" --gpu-memory 1 -o "$out/x.png"
check zarr_cells 0 "" -- "$bin" convert synthetic:cells:24:3 --chunk 8 -o "$out/cells.ome.zarr"
check zarr_cells_render 0 "" -- "$bin" render "$out/cells.ome.zarr" --size 24x24 -o "$out/zarr-cells.exr"
same_image zarr_channels_are_kept "$out/cells.exr" "$out/zarr-cells.exr"
check zarr_exists 2 "exists; remove it or give another name" -- "$bin" convert synthetic:sphere:8 \
  -o "$out/cells.ome.zarr"
check zarr_no_folder 2 "does not exist" -- "$bin" convert synthetic:sphere:8 -o "$out/nosuch/x.ome.zarr"
check zarr_bad_chunk 2 "--chunk" -- "$bin" convert synthetic:sphere:8 --chunk 3 -o "$out/x.ome.zarr"
check zarr_bad_codec 2 "--compressor" -- "$bin" convert synthetic:sphere:8 --compressor lzma \
  -o "$out/x.ome.zarr"
check zarr_float_labels 2 "a label map holds integer ids" -- "$bin" convert synthetic:sphere:8 \
  --labels -o "$out/x.ome.zarr"
if [ ! -e "$out/x.ome.zarr" ] && [ ! -e "$out/x.ome.zarr.partial" ]; then
  ok zarr_refusals_leave_nothing
else
  fail "zarr: a refused convert left a store behind"
fi
echo "$pass passed, $fails failed"
[ "$fails" -eq 0 ]
