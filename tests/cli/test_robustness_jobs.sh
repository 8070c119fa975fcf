#!/usr/bin/env bash
# Hostile input, round 4 (docs/robustness.md): one check per class. A movie job checks all its
# outputs before its first frame and removes only what it wrote; user errors exit 2 with the
# user's own file name; numbers keep their setting's range in files too; no accepted input makes
# a non-finite pixel; reads and bakes have bounded costs.
set -u
bin="$1"
out="$2"
probe="$3"
rm -rf "$out"
mkdir -p "$out"
fails=0
pass=0
# Polls wait for a condition, up to 30 s times this factor (a loaded machine is only slower).
factor="${TFS_TEST_TIMEOUT_FACTOR:-1}"

# shellcheck source=tests/cli/check.sh
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"

cat > "$out/k.scene.json" <<'JSON'
{"format": "tfstudio.scene", "version": 1, "volume": {"path": "synthetic:marschner-lobb:16"},
 "transferFunction": {"space": "normalized", "color": [{"x": 0, "rgb": [1, 0.5, 0]}],
   "opacity": [{"x": 0, "alpha": 0}, {"x": 1, "alpha": 0.3}]},
 "image": {"width": 24, "height": 16}}
JSON

# digest DIR: every entry's name, kind and content, so that "the disk as it was" is one string.
digest() {
  (cd "$1" && find . -mindepth 1 | LC_ALL=C sort | while read -r f; do
    if [ -L "$f" ]; then echo "$f -> $(readlink "$f")"
    elif [ -p "$f" ]; then echo "$f fifo"
    elif [ -f "$f" ]; then echo "$f $(sha1sum < "$f" | cut -c1-12)"
    else echo "$f other"; fi
  done)
}

# ---- 1. Movie outputs: checked as a whole before frame 0; a clean-up removes only its own ----
seq="$out/seq"
mkdir -p "$seq"
check earlier_run 0 "" -- "$bin" movie --scene "$out/k.scene.json" --duration 0.2 --fps 10 \
  -o "$seq/f%04d.png"
ln -s /dev/null "$seq/f0003.png"  # a device where a frame goes
before=$(digest "$seq")

# A refusal (frame 5's folder is not there: a dangling link) leaves the disk as it was.
ln -s "$out/nosuch/f.png" "$seq/f0005.png"
before5=$(digest "$seq")
check refused_frame_5 2 "f0005.png.*does not exist" -- "$bin" movie --scene "$out/k.scene.json" \
  --duration 1 --fps 10 -o "$seq/f%04d.png"
if [ "$(digest "$seq")" = "$before5" ]; then ok "a refusal wrote nothing"; else
  fail "a refusal changed $seq: $(diff <(echo "$before5") <(digest "$seq"))"; fi
rm "$seq/f0005.png"

# A failure part-way (frame 6 is a FIFO that nobody reads) removes the temporaries only: the
# earlier run's frames, the device and the FIFO stay.
mkfifo "$seq/f0006.png"
before6=$(digest "$seq")
check fails_at_frame_6 2 "f0006.png: cannot write: a FIFO that no process reads" -- "$bin" movie \
  --scene "$out/k.scene.json" --duration 1 --fps 10 -o "$seq/f%04d.png"
if [ "$(digest "$seq")" = "$before6" ] && [ -c /dev/null ]; then
  ok "a failure at frame 6 left the earlier frames, the device and the FIFO as they were"
else
  fail "a failure changed $seq: $(diff <(echo "$before6") <(digest "$seq"))"
fi
rm "$seq/f0006.png"

# Ctrl+C part-way: the same.
"$bin" movie --scene "$out/k.scene.json" --duration 100 --fps 10 -o "$seq/f%04d.png" \
  > /dev/null 2> "$out/cancel.stderr" &
pid=$!
for _ in $(seq 1 $((300 * factor))); do
  grep -q "frame 6/" "$out/cancel.stderr" 2>/dev/null && break
  sleep 0.1
done
kill -INT "$pid"
wait "$pid"
rc=$?
if [ "$rc" = 130 ] && [ "$(digest "$seq")" = "$before" ]; then
  ok "Ctrl+C at frame 6: exit 130, the earlier frames and the device as they were"
else
  fail "Ctrl+C: exit $rc; $(diff <(echo "$before") <(digest "$seq"))"
fi

# Outputs that collide with inputs, or with each other, are refused before any frame.
mkdir -p "$out/keys"
cp "$out/k.scene.json" "$out/keys/k0000.scene.json"
sed 's/"width": 24/"width": 26/' "$out/k.scene.json" > "$out/keys/k0001.scene.json"
keys=$(digest "$out/keys")
check scenes_over_keyframes 2 "k0000.scene.json: frame 0's scene would overwrite a keyframe's scene" -- \
  "$bin" movie --scene "$out/keys/k0000.scene.json" --scene "$out/keys/k0001.scene.json" \
  --duration 0.3 --fps 10 -o "$out/keys/f%04d.png" --write-scenes "$out/keys/k%04d.scene.json"
check outputs_collide 2 "are one file" -- "$bin" movie --scene "$out/keys/k0000.scene.json" \
  --duration 0.3 --fps 10 -o "$out/keys/same%04d.exr" --write-scenes "$out/keys/same%04d.exr"
ln -s "$out/k.scene.json" "$out/keys/link0000.png"
check frame_over_input_link 2 "would overwrite a keyframe's scene" -- "$bin" movie \
  --scene "$out/k.scene.json" --duration 0.3 --fps 10 -o "$out/keys/link%04d.png"
rm "$out/keys/link0000.png"
if [ "$(digest "$out/keys")" = "$keys" ]; then ok "collisions wrote nothing"; else
  fail "collisions changed keys/: $(diff <(echo "$keys") <(digest "$out/keys"))"; fi

# ---- 2. Exit codes: user errors are 2 and name the user's file ----
mkdir -p "$out/d0000"
check folder_of_frame_1 2 "d0001/f.png: the folder .* does not exist" -- "$bin" movie \
  --scene "$out/k.scene.json" --duration 0.3 --fps 10 -o "$out/d%04d/f.png"
if [ -z "$(ls -A "$out/d0000")" ]; then ok "nothing in d0000"; else fail "d0000 holds $(ls "$out/d0000")"; fi
# Every --fps the range admits makes a movie (an MP4's time base included); below it, exit 2.
for fps in 0.01 0.3 29.97 999.9999 1000; do
  duration=$(awk -v f="$fps" 'BEGIN { print 2 / f }')  # three frames
  if "$bin" movie --scene "$out/k.scene.json" --duration "$duration" --fps "$fps" -o "$out/fps.mp4" \
      > "$out/fps.stdout" 2> "$out/fps.stderr"; then
    ok "--fps $fps makes a movie"
  else
    rc=$?
    if [ "$rc" = 2 ] && ! grep -q partial "$out/fps.stderr" && grep -q "fps.mp4\|--fps" "$out/fps.stderr"; then
      ok "--fps $fps: refused with exit 2, naming the movie"
    else
      fail "--fps $fps: exit $rc: $(cat "$out/fps.stderr")"
    fi
  fi
done
check fps_below_range 2 "--fps" -- "$bin" movie --scene "$out/k.scene.json" --fps 1e-9 \
  -o "$out/never.mp4"
# A plane far larger than the memory left (ulimit -v): exit 2, no advice to use a missing flag.
# (AddressSanitizer reserves terabytes of shadow memory, which no ulimit -v admits.)
if [ -z "${ASAN_OPTIONS:-}" ]; then
  truncate -s 144000000 "$out/wide.raw"
  (ulimit -v 1500000 && "$bin" slice "$out/wide.raw" --raw-dims 12000,12000,1 --raw-type uint8 \
    --plane coronal -o "$out/wide.png") > "$out/wide.stdout" 2> "$out/wide.stderr"
  rc=$?
  if [ "$rc" = 2 ] && grep -q "wide.raw: the coronal plane is too large" "$out/wide.stderr" &&
      ! grep -q "smaller --size" "$out/wide.stderr"; then
    ok "slice of a 12000x12000 plane: exit 2 with the file and what to do"
  else
    fail "slice of a huge plane: exit $rc: $(cat "$out/wide.stderr")"
  fi
  rm -f "$out/wide.raw"
fi
cat > "$out/anim.json" <<JSON
{"format": "tfstudio.animation", "version": 1, "fps": 10,
 "keyframes": [{"time": 0, "scene": "$out/k.scene.json"}]}
JSON
cp "$out/anim.json" "$out/a0000.json"
check scenes_over_animation 2 "a0000.json: frame 0's scene would overwrite an input" -- "$bin" movie \
  --animation "$out/a0000.json" -o "$out/never%04d.png" --write-scenes "$out/a%04d.json"
# The GUI's --export-movie (a build without the GUI, as the sanitizers', says so with exit 3).
if ! "$bin" --help 2>&1 | grep -q "built without the GUI"; then
  check gui_export_missing_folder 2 "nosuch" -- "$bin" --animation "$out/anim.json" \
    --export-movie "$out/nosuch/m.mp4" --screenshot "$out/shot.png"
  check gui_export_needs_animation 2 "needs --animation" -- "$bin" \
    --export-movie "$out/m.mp4" --screenshot "$out/shot.png"
fi

# ---- 3. Numbers in files keep their flag's range; vectors normalised without overflow ----
sed 's/"fps": 10/"fps": 10, "orbit": 1e308/' "$out/anim.json" > "$out/orbit.json"
check animation_orbit 2 "orbit.json: orbit: expected a number in \[-36000, 36000\], got 1e+308" -- \
  "$bin" movie --animation "$out/orbit.json" -o "$out/never%04d.png"
check light_huge 0 "" -- "$bin" render synthetic:marschner-lobb:16 --size 24x16 --shadows on \
  --light world:1e308,1e308,0 -o "$out/light-huge.exr"
check light_unit 0 "" -- "$bin" render synthetic:marschner-lobb:16 --size 24x16 --shadows on \
  --light world:1,1,0 -o "$out/light-unit.exr"
d=$("$probe" --max-diff "$out/light-huge.exr" "$out/light-unit.exr") || d=unreadable
if [ "$d" = 0 ]; then ok "world:1e308,1e308,0 is world:1,1,0"; else fail "huge light: max difference $d"; fi
check light_tiny 0 "" -- "$bin" render synthetic:marschner-lobb:16 --size 24x16 --shadows on \
  --light world:1e-310,1e-310,0 -o "$out/light-tiny.exr"
d=$("$probe" --max-diff "$out/light-tiny.exr" "$out/light-unit.exr") || d=unreadable
if [ "$d" = 0 ]; then ok "world:1e-310,1e-310,0 is world:1,1,0"; else fail "tiny light: max difference $d"; fi
check light_zero 2 "--light" -- "$bin" render synthetic:marschner-lobb:16 --size 24x16 \
  --shadows on --light world:0,0,0 -o "$out/never.exr"
check pv_light_huge 0 "" -- "$bin" export-paraview synthetic:marschner-lobb:16 --size 24x16 \
  --shadows on --light world:1e308,1e308,0 -o "$out/light.py"
if grep -q "TOWARD_LIGHT = \[0.7071" "$out/light.py"; then ok "ParaView gets the huge light's unit vector"; else
  fail "ParaView's light: $(grep TOWARD_LIGHT "$out/light.py")"; fi

# ---- 4. No accepted value makes a non-finite pixel ----
for g in 0.99999999 -0.99999999 0.9999999999999999; do
  for mode in exact volume; do
    name="phase_${g}_$mode"
    check "$name" 0 "" -- "$bin" render synthetic:marschner-lobb:16 --size 24x16 --shadows on \
      --shadow-mode "$mode" --light camera:180,0 --anisotropy "$g" -o "$out/$name.exr"
    n=$("$probe" --finite "$out/$name.exr") && ok "$name: every pixel finite" ||
      fail "$name: $n non-finite values"
  done
done
python3 - "$out/nan.nrrd" <<'PY'
import struct, sys
vals = [float(i) for i in range(64)]
vals[27] = float("nan")
vals[28] = float("inf")
head = b"NRRD0004\ntype: float\ndimension: 3\nsizes: 4 4 4\nendian: little\nencoding: raw\n\n"
open(sys.argv[1], "wb").write(head + struct.pack("<64f", *vals))
PY
cat > "$out/ramp.json" <<'JSON'
{"format": "tfstudio.transfer-function", "version": 1, "space": "normalized",
 "color": [{"x": 0, "rgb": [1, 1, 1]}], "opacity": [{"x": 0, "alpha": 0}, {"x": 1, "alpha": 1}]}
JSON
for how in window tf; do
  flag=(--window 32,64)
  [ "$how" = tf ] && flag=(--tf "$out/ramp.json")
  check "slice_nan_$how" 0 "" -- "$bin" slice "$out/nan.nrrd" --plane axial --index 1 "${flag[@]}" \
    -o "$out/slice-nan-$how.exr"
  n=$("$probe" --finite "$out/slice-nan-$how.exr") && ok "slice through NaN and Inf ($how): finite" ||
    fail "slice through NaN ($how): $n non-finite values"
done

# ---- 5. Bounded costs: sizes capped before reading, counts capped before baking ----
python3 - "$out/widgets.json" <<'PY'
import json, sys
w = [{"type": "rectangle", "v0": i, "v1": i + 1, "g0": 0, "g1": 1, "rgb": [1, 1, 1], "alpha": 0.5}
     for i in range(5000)]
json.dump({"format": "tfstudio.transfer-function", "version": 2,
           "color": [{"x": 0, "rgb": [1, 1, 1]}], "opacity": [{"x": 0, "alpha": 0}],
           "widgets": w}, open(sys.argv[1], "w"))
PY
check many_widgets 2 "widgets.json: widgets: 5000 widgets; a TF holds at most 256" -- "$bin" render \
  synthetic:marschner-lobb:16 --size 24x16 --tf "$out/widgets.json" -o "$out/never.png"
truncate -s 1G "$out/sparse.animation.json"
start=$(date +%s)
check sparse_animation 2 "sparse.animation.json: larger than 64 MiB" -- "$bin" movie \
  --animation "$out/sparse.animation.json" -o "$out/never%04d.png"
truncate -s 100M "$out/sparse.json"
check sparse_preset 2 "sparse.json: larger than 64 MiB" -- "$bin" render synthetic:marschner-lobb:16 \
  --size 24x16 --tf "$out/sparse.json" -o "$out/never.png"
if [ $(( $(date +%s) - start )) -lt $((20 * factor)) ]; then ok "huge files are refused unread"; else
  fail "refusing huge files took $(( $(date +%s) - start )) s"; fi
rm -f "$out/sparse.animation.json" "$out/sparse.json"
if ls "$out"/never* > /dev/null 2>&1; then fail "a refused command wrote $(ls "$out"/never*)"; fi

echo "$pass passed, $fails failed"
[ "$fails" -eq 0 ]
