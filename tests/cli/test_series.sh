#!/usr/bin/env bash
# Time series (docs/contract.md §13): --time of a 4D file, a folder or a glob equals the step
# alone; linear interpolation equals the blended volume; folders sort naturally; movie --play
# frames equal render --time of each step; a scene's volume.time equals the flag; bad steps
# are refused naming the step or the flag.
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

python3 "$src/tests/support/write_series.py" "$out/s" || { echo "FAIL the fixtures"; exit 1; }
view=(--size 24x24 --elevation 25 --azimuth 40 --step 0.3)
check step_alone 0 "" -- "$bin" render "$out/s/steps/s10.nrrd" "${view[@]}" -o "$out/alone10.exr"
for kind in 4d.nrrd 4d-gz.nrrd 4d.nii steps; do
  check "time_$kind" 0 "showing step 10" -- "$bin" render "$out/s/$kind" --time 10 "${view[@]}" \
    -o "$out/t10-$kind.exr"
  same_image "time_10_of_${kind}_is_the_step" "$out/t10-$kind.exr" "$out/alone10.exr"
done
# A glob, and the nearest step of a fraction (10.4 -> 10; 9.5 -> 10: halves round up).
check time_glob 0 "" -- "$bin" render "$out/s/steps/s*.nrrd" --time 10.4 "${view[@]}" -o "$out/glob.exr"
same_image glob_nearest_is_the_step "$out/glob.exr" "$out/alone10.exr"
check time_half 0 "" -- "$bin" render "$out/s/4d.nrrd" --time 9.5 "${view[@]}" -o "$out/half.exr"
same_image half_rounds_up "$out/half.exr" "$out/alone10.exr"
# Linear: 0.75 step 1 + 0.25 step 2, voxel by voxel, before classification.
check blend_file 0 "" -- "$bin" render "$out/s/blend.nrrd" "${view[@]}" -o "$out/blend.exr"
check time_linear 0 "time 1.25 (linear)" -- "$bin" render "$out/s/4d.nrrd" --time 1.25 \
  --time-interpolation linear "${view[@]}" -o "$out/linear.exr"
same_image linear_is_the_blended_volume "$out/linear.exr" "$out/blend.exr"
check linear_folder 0 "" -- "$bin" render "$out/s/steps" --time 1.25 --time-interpolation linear \
  "${view[@]}" -o "$out/linear-folder.exr"
same_image linear_of_a_folder_too "$out/linear-folder.exr" "$out/blend.exr"
# A scene's volume.time and timeInterpolation equal the flags.
cat > "$out/t.scene.json" <<JSON
{"format": "tfstudio.scene", "version": 1,
 "volume": {"path": "$out/s/4d.nrrd", "time": 1.25, "timeInterpolation": "linear"},
 "camera": {"azimuth": 40, "elevation": 25}, "render": {"step": 0.3},
 "image": {"width": 24, "height": 24}}
JSON
check scene_time 0 "" -- "$bin" render --scene "$out/t.scene.json" -o "$out/scene.exr"
same_image scene_time_is_the_flags "$out/scene.exr" "$out/linear.exr"
# movie --play: frame k at time k (4 frames over 0 .. 3) equals render --time k.
check movie_play 0 "" -- "$bin" movie --scene "$out/t.scene.json" --time-interpolation nearest \
  --play 0,3 --duration 0.3 --fps 10 -o "$out/f%04d.exr"
for k in 0 1 2 3; do
  check "render_time_$k" 0 "" -- "$bin" render "$out/s/4d.nrrd" --time "$k" "${view[@]}" -o "$out/r$k.exr"
  same_image "movie_frame_${k}_is_render_time_$k" "$out/f000$k.exr" "$out/r$k.exr"
done
# Other commands take the step too.
check probe_time 0 "" -- "$bin" probe "$out/s/4d.nrrd" --time 10 --size 24x24 --pixel 12,12
check probe_alone 0 "" -- "$bin" probe "$out/s/steps/s10.nrrd" --size 24x24 --pixel 12,12
if diff <(grep -v "^volume:" "$out/probe_time.stdout") \
  <(grep -v "^volume:" "$out/probe_alone.stdout") > /dev/null; then
  ok probe_time_is_the_step
else
  fail "probe --time 10 differs from the step alone"
fi
check slice_time 0 "" -- "$bin" slice "$out/s/4d.nrrd" --time 3 --plane axial -o "$out/slice3.png"
check export_time 0 "" -- "$bin" export-paraview "$out/s/4d.nrrd" --time 3 -o "$out/pv.py"
if grep -q "the step of a time series TF Studio shows" "$out/pv.py" && [ -s "$out/pv.raw" ]; then
  ok export_paraview_says_which_step
else
  fail "export-paraview --time: the script does not say it is one step"
fi
check bench_play 0 "" -- "$bin" bench "$out/s/4d.nrrd" --play --size 16x16 --frames 2 --warmup 0 \
  --play-frames 30 --json "$out/play.json"
if grep -q "steps shown" "$out/bench_play.stdout" && grep -q '"steps_per_second"' "$out/play.json"; then
  ok bench_play_reports
else
  fail "bench --play: no playback figures"; cat "$out/bench_play.stdout"
fi
# Refusals name the flag, the field or the step.
check time_beyond 2 "time 12 is outside the series' steps 0 .. 11" -- "$bin" render "$out/s/4d.nrrd" \
  --time 12 -o "$out/x.png"
check time_nan 2 "--time" -- "$bin" render "$out/s/4d.nrrd" --time nan -o "$out/x.png"
check time_single 2 "outside the series' one step" -- "$bin" render "$out/s/steps/s1.nrrd" --time 1 \
  -o "$out/x.png"
check grid_differs 2 "s1.nrrd: 6x5x3 voxels; step 0 has 6x5x4" -- "$bin" render "$out/s/odd" \
  --time 1 -o "$out/x.png"
check bad_interpolation 2 "--time-interpolation" -- "$bin" render "$out/s/4d.nrrd" \
  --time-interpolation cubic -o "$out/x.png"
echo '{"format": "tfstudio.scene", "version": 1, "volume": {"path": "x.nrrd", "time": "late"}}' \
  > "$out/bad.scene.json"
check scene_bad_time 2 "volume.time: expected a number" -- "$bin" render --scene "$out/bad.scene.json" \
  -o "$out/x.png"
check play_beyond 2 "--play: time 20 is outside" -- "$bin" movie --scene "$out/t.scene.json" \
  --play 0,20 -o "$out/m%04d.png"
echo "$pass passed, $fails failed"
[ "$fails" -eq 0 ]
