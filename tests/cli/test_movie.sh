#!/usr/bin/env bash
# tfstudio movie (docs/contract.md §4, §8): every frame is exactly `render --scene` of its interpolated
# scene; the interpolation's closed forms seen through the files; N = round(duration·fps) + 1;
# the MP4 as ffprobe sees it; the progress lines; errors before any frame; Ctrl+C leaves nothing.
set -u
bin="$1"
out="$2"
probe="$3"
rm -rf "$out"
mkdir -p "$out"
fails=0
pass=0

# shellcheck source=tests/cli/check.sh
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"

# Three keyframes that differ in camera, TF (colour, opacity and reference step), a number
# (the background) and a switch (shading).
cat > "$out/a.scene.json" <<'JSON'
{"format": "tfstudio.scene", "version": 1, "volume": {"path": "synthetic:marschner-lobb:24"},
 "transferFunction": {"name": "a", "space": "data", "referenceStep": 1,
   "color": [{"x": 0, "rgb": [1, 0, 0]}, {"x": 255, "rgb": [1, 1, 0]}],
   "opacity": [{"x": 0, "alpha": 0}, {"x": 128, "alpha": 0.05}, {"x": 255, "alpha": 0.3}]},
 "render": {"background": [0, 0, 0], "shading": {"enabled": false}},
 "camera": {"azimuth": 350, "elevation": 10, "zoom": 1},
 "image": {"width": 40, "height": 30}}
JSON
cat > "$out/b.scene.json" <<'JSON'
{"format": "tfstudio.scene", "version": 1, "volume": {"path": "synthetic:marschner-lobb:24"},
 "transferFunction": {"name": "b", "space": "data", "referenceStep": 0.5,
   "color": [{"x": 0, "rgb": [0, 0, 1]}, {"x": 100, "rgb": [0, 1, 1]}, {"x": 255, "rgb": [1, 1, 1]}],
   "opacity": [{"x": 0, "alpha": 0}, {"x": 200, "alpha": 0.2}, {"x": 255, "alpha": 0.4}]},
 "render": {"background": [0.1, 0.2, 0.3], "shading": {"enabled": true}},
 "camera": {"azimuth": 40, "elevation": 30, "zoom": 1.6},
 "image": {"width": 40, "height": 30}}
JSON
sed 's/"azimuth": 40/"azimuth": 100/' "$out/b.scene.json" > "$out/c.scene.json"

# Frames 0..8 at 10 fps over keyframes at 0, 0.5 and 0.8 s.
mkdir -p "$out/seq"
check sequence 0 "frame 9/9 frames" -- "$bin" movie --scene "$out/a.scene.json" \
  --scene "$out/b.scene.json" --scene "$out/c.scene.json" --times 0,0.5,0.8 --fps 10 \
  -o "$out/seq/f%04d.exr" --write-scenes "$out/seq/s%04d.scene.json"
frames=$(find "$out/seq" -name 'f*.exr' | wc -l)
scenes=$(find "$out/seq" -name 's*.scene.json' | wc -l)
if [ "$frames" = 9 ] && [ "$scenes" = 9 ]; then
  ok "N = round(0.8 * 10) + 1 = 9 frames and 9 scenes"
else
  fail "frames: $frames frames, $scenes scenes, expected 9 of each"
fi

# frames_equal_scenes DIR WHAT K...: frame DIR/fK.exr is render --scene of DIR/sK.scene.json, to
# the last bit, for each K; says "WHAT equal render --scene of their scenes" when all are.
frames_equal_scenes() {
  local dir="$1" what="$2" same=0 k d
  shift 2
  for k in "$@"; do
    "$bin" render --scene "$dir/s$k.scene.json" -o "$dir/r$k.exr" > /dev/null 2>&1
    d=$("$probe" --max-diff "$dir/f$k.exr" "$dir/r$k.exr") || d=unreadable
    if [ "$d" = 0 ]; then
      same=$((same + 1))
    else
      fail "$what: frame $k: max difference $d against render --scene"
    fi
  done
  if [ "$same" = "$#" ]; then
    ok "$what equal render --scene of their scenes (max difference 0)"
  fi
}

frames_equal_scenes "$out/seq" "frames 0-2, 4-6 and 8" 0000 0001 0002 0004 0005 0006 0008
d=$("$probe" --max-diff "$out/seq/f0000.exr" "$out/seq/f0004.exr") || d=unreadable
if python3 -c "import sys; sys.exit(not float(sys.argv[1]) > 0.01)" "$d" 2>/dev/null; then
  ok "the frames move (frame 0 against 4: $d)"
else
  fail "frame 0 and 4 differ by $d"
fi

# The interpolated scenes against the closed forms of docs/contract.md §8.
if python3 - "$out" <<'PY'
import json, math, sys
out = sys.argv[1]
s = lambda k: json.load(open(f"{out}/seq/s{k:04d}.scene.json"))
f2 = s(2)  # u = 0.4 between a (0 s) and b (0.5 s)
u = 0.4
cam = f2["camera"]
assert abs(cam["azimuth"] - (350 + 50 * u - 360)) < 1e-9, cam["azimuth"]  # the shorter arc
assert abs(cam["zoom"] - 1.6 ** u) < 1e-12, cam["zoom"]  # linear in log(zoom)
assert abs(cam["elevation"] - (10 + 20 * u)) < 1e-12
assert abs(f2["render"]["background"][2] - 0.3 * u) < 1e-12
assert f2["render"]["shading"]["enabled"] is False  # a's switch until the next keyframe
assert s(4)["render"]["shading"]["enabled"] is False and s(5)["render"]["shading"]["enabled"] is True
tf = f2["transferFunction"]
assert tf["referenceStep"] == 1  # a's
# b's alpha 0.2 at x = 200 (per half voxel) is 1 - 0.8^2 per voxel; a's is linear there.
a200 = 0.05 + (0.3 - 0.05) * (200 - 128) / (255 - 128)
want = (1 - u) * a200 + u * (1 - 0.8 ** 2)
got = [p["alpha"] for p in tf["opacity"] if p["x"] == 200][0]
assert abs(got - want) < 1e-12, (got, want)
xs = [p["x"] for p in tf["opacity"]]
assert xs == [0, 128, 200, 255], xs  # the union of both curves' knots
c100 = [p["rgb"] for p in tf["color"] if p["x"] == 100][0]
ra = [1, 100 / 255, 0]
want_c = [(1 - u) * ra[i] + u * [0, 1, 1][i] for i in range(3)]
assert all(abs(c100[i] - want_c[i]) < 1e-12 for i in range(3)), (c100, want_c)
PY
then ok "frame 2's scene: shorter arc, log zoom, union of knots, reference step, held switch"
else fail "frame 2's scene does not meet the closed forms"; fi

# A turntable: one scene and --orbit 360: the last frame is the first again.
mkdir -p "$out/turn"
check turntable 0 "" -- "$bin" movie --scene "$out/a.scene.json" --orbit 360 --duration 1 --fps 4 \
  -o "$out/turn/t%02d.exr" --write-scenes "$out/turn/t%02d.scene.json"
d=$("$probe" --max-diff "$out/turn/t00.exr" "$out/turn/t04.exr") || d=unreadable
if [ "$d" = 0 ]; then ok "turntable: frame 4 (360 degrees) equals frame 0"; else fail "turntable ends differ by $d"; fi
"$bin" render --scene "$out/turn/t02.scene.json" -o "$out/turn/r02.exr" > /dev/null 2>&1
d=$("$probe" --max-diff "$out/turn/t02.exr" "$out/turn/r02.exr") || d=unreadable
az=$(python3 -c "import json; print(json.load(open('$out/turn/t02.scene.json'))['camera']['azimuth'])")
if [ "$d" = 0 ] && python3 -c "import sys; sys.exit(abs(float('$az') - 170) > 1e-9)"; then
  ok "turntable: frame 2 at azimuth 350 + 180 = $az equals render --scene"
else
  fail "turntable frame 2: azimuth $az, max difference $d"
fi

# The same keyframes from an animation file: the same frames.
cat > "$out/anim.json" <<'JSON'
{"format": "tfstudio.animation", "version": 1, "fps": 10,
 "keyframes": [{"time": 0, "scene": "a.scene.json"}, {"time": 0.5, "scene": "b.scene.json"},
               {"time": 0.8, "scene": "c.scene.json"}]}
JSON
mkdir -p "$out/anim"
check animation_file 0 "" -- "$bin" movie --animation "$out/anim.json" -o "$out/anim/f%04d.exr"
d=$("$probe" --max-diff "$out/anim/f0003.exr" "$out/seq/f0003.exr") || d=unreadable
if [ "$d" = 0 ]; then ok "the animation file makes the same frame 3"; else fail "animation file frame 3 differs by $d"; fi

# An MP4 as ffprobe sees it.
check mp4 0 "" -- "$bin" movie --scene "$out/a.scene.json" --scene "$out/b.scene.json" --duration 0.8 \
  --fps 10 --size 48x32 -o "$out/m.mp4"
info=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries \
  stream=codec_name,width,height,pix_fmt,nb_read_frames,r_frame_rate -of csv=p=0 "$out/m.mp4" 2>&1)
if [ "$info" = "h264,48,32,yuv420p,10/1,9" ]; then
  ok "m.mp4: H.264, 48x32, yuv420p, 10 fps, 9 frames"
else
  fail "m.mp4: ffprobe says '$info'"
fi
if find "$out" -maxdepth 1 -name '*partial*' | grep -q .; then fail "a temporary movie was left behind"; fi

# Labels (docs/contract.md §9): one map over every frame, each frame's table and mode from its keyframe
# (labels do not blend), the flags over them as render --scene takes them; each frame is render
# --scene of its scene, which carries them.
printf '1 one 0 255 0 255\n' > "$out/one.ctbl"
sed 's|"path": "synthetic:marschner-lobb:24"}|"path": "synthetic:marschner-lobb:24", "labels": {"path": "synthetic:constant:24,24,24:1"}}|' \
  "$out/a.scene.json" > "$out/a-one.scene.json"
sed 's|"path": "synthetic:marschner-lobb:24"}|"path": "synthetic:marschner-lobb:24", "labels": {"path": "synthetic:constant:24,24,24:1", "mode": "off"}}|' \
  "$out/b.scene.json" > "$out/b-off.scene.json"
mkdir -p "$out/lab"
check movie_labels 0 "" -- "$bin" movie --scene "$out/a-one.scene.json" --scene "$out/b-off.scene.json" \
  --duration 0.3 --fps 10 --label-table "$out/one.ctbl" \
  -o "$out/lab/f%04d.exr" --write-scenes "$out/lab/s%04d.scene.json"
if grep -q "labels synthetic:constant:24,24,24:1 (1 ids)" "$out/movie_labels.stdout"; then
  ok "the movie names its label map"
else
  fail "movie_labels: $(cat "$out/movie_labels.stdout")"
fi
frames_equal_scenes "$out/lab" "labelled frames" 0000 0002 0003
read -r _ _ _ _ r0 g0 _ _ < <("$probe" "$out/lab/f0000.exr" 20 15) || true
if python3 -c "import sys; r, g = map(float, sys.argv[1:3]); sys.exit(not (r == 0 and g > 0.1))" \
  "${r0:-1}" "${g0:-0}" 2>/dev/null; then
  ok "frame 0 shows label 1 in the table's green ($r0 $g0)"
else
  fail "frame 0 at the centre: r ${r0:-?} g ${g0:-?}, expected label 1's green"
fi
"$bin" movie --scene "$out/a.scene.json" --scene "$out/b.scene.json" --duration 0.3 --fps 10 \
  -o "$out/lab/p%04d.exr" > /dev/null 2>&1
d=$("$probe" --max-diff "$out/lab/f0003.exr" "$out/lab/p0003.exr") || d=unreadable
if [ "$d" = 0 ]; then
  ok "frame 3 (keyframe 1, mode off) is the TF alone, bit for bit"
else
  fail "frame 3, mode off, differs from the movie without labels by $d"
fi
check movie_labels_flag 0 "" -- "$bin" movie --scene "$out/a.scene.json" --scene "$out/b.scene.json" \
  --duration 0.2 --fps 10 --labels synthetic:constant:24,24,24:1 -o "$out/lab/g%04d.png"
if grep -q "labels synthetic:constant:24,24,24:1" "$out/movie_labels_flag.stdout"; then
  ok "--labels puts a map on keyframes without one"
else
  fail "movie_labels_flag: $(cat "$out/movie_labels_flag.stdout")"
fi

# Refused before any frame, with the reason; nothing written.
mkdir -p "$out/none"
check movie_table_alone 2 "--label-table: needs a label map" -- "$bin" movie \
  --scene "$out/a.scene.json" --label-table "$out/one.ctbl" -o "$out/none/x.mp4"
sed 's|synthetic:constant:24,24,24:1|synthetic:constant:24,24,24:2|' "$out/b-off.scene.json" > "$out/b-two.scene.json"
check movie_two_maps 2 "is not the other keyframes' synthetic:constant:24,24,24:1 (a movie shows one label map" -- \
  "$bin" movie --scene "$out/a-one.scene.json" --scene "$out/b-two.scene.json" -o "$out/none/f%04d.png"
check odd_mp4 2 "needs an even width and height, and 41x30 is not (try --size 42x30" -- "$bin" movie \
  --scene "$out/a.scene.json" --size 41x30 -o "$out/none/odd.mp4"
check times_not_increasing 2 "keyframe 1 (.*): time 0.5 does not come after keyframe 0's 0.5" -- "$bin" movie \
  --scene "$out/a.scene.json" --scene "$out/b.scene.json" --times 0.5,0.5 -o "$out/none/f%04d.png"
check times_count 2 "--times" -- "$bin" movie --scene "$out/a.scene.json" --scene "$out/b.scene.json" \
  --times 0 -o "$out/none/f%04d.png"
sed 's/marschner-lobb:24/sphere:8/' "$out/b.scene.json" > "$out/other.scene.json"
check two_volumes 2 "other.scene.json): its volume synthetic:sphere:8 is not keyframe 0's synthetic:marschner-lobb:24 (a movie shows one volume)" -- \
  "$bin" movie --scene "$out/a.scene.json" --scene "$out/other.scene.json" -o "$out/none/f%04d.png"
check missing_folder 2 "nosuch" -- "$bin" movie --scene "$out/a.scene.json" -o "$out/nosuch/m.mp4"
check no_pattern 2 "needs exactly one %04d" -- "$bin" movie --scene "$out/a.scene.json" \
  -o "$out/none/frames.png"
check both_keyframe_sources 2 "give it or --scene, not both" -- "$bin" movie --animation "$out/anim.json" \
  --scene "$out/a.scene.json" -o "$out/none/f%04d.png"
check no_keyframes 2 "no keyframes" -- "$bin" movie -o "$out/none/f%04d.png"
if [ -z "$(ls -A "$out/none")" ]; then ok "refused movies wrote nothing"; else fail "refused movies wrote $(ls "$out/none")"; fi

# Ctrl+C: the loop stops after the frame in hand and removes what it wrote.
for kind in seq mp4; do
  mkdir -p "$out/cancel-$kind"
  target="$out/cancel-$kind/f%04d.png"
  [ "$kind" = mp4 ] && target="$out/cancel-$kind/m.mp4"
  "$bin" movie --scene "$out/a.scene.json" --size 64x64 --duration 100 --fps 10 -o "$target" \
    > /dev/null 2> "$out/cancel-$kind.stderr" &
  pid=$!
  for _ in $(seq 1 300); do
    grep -q "frame 3/" "$out/cancel-$kind.stderr" 2>/dev/null && break
    sleep 0.1
  done
  kill -INT "$pid"
  wait "$pid"
  rc=$?
  left=$(ls -A "$out/cancel-$kind")
  if [ "$rc" = 130 ] && [ -z "$left" ] && grep -q "nothing was written" "$out/cancel-$kind.stderr"; then
    ok "Ctrl+C ($kind): exit 130, nothing left"
  else
    fail "Ctrl+C ($kind): exit $rc, left '$left'"; tail -3 "$out/cancel-$kind.stderr"
  fi
done

echo "$pass passed, $fails failed"
[ "$fails" -eq 0 ]
