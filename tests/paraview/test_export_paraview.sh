#!/usr/bin/env bash
# The hand-off to ParaView (docs/contract.md §4): `tfstudio export-paraview` writes a pvpython
# script; pvbatch renders it on one process and, through mpiexec, on two ranks (ParaView splits the
# image data and composites with IceT). The 1- and 2-rank images must agree within 1/255 mean, and
# both must show our view: the same silhouette (overlap of the lit pixels) and a mean RGB
# difference within what ParaView's different sampling explains (measured in the README).
# Usage: test_export_paraview.sh TFSTUDIO WORK_DIR SOURCE_DIR IMAGE_PROBE
set -euo pipefail
tfstudio="$1"
work="$2"
src="$3"
probe="$4"
for tool in pvbatch mpiexec Xvfb; do
  command -v "$tool" > /dev/null || { echo "FAIL: $tool is missing (scripts/setup installs it)"; exit 1; }
done
rm -rf "$work"
mkdir -p "$work"

# pvbatch needs an X display for its render window: our own Xvfb on a free number, never reset
# (a server that resets when its last client leaves refuses the next one while it does).
n=120
while [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ]; do n=$((n + 1)); done
Xvfb ":$n" -screen 0 1280x800x24 -nolisten tcp -noreset > "$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2> /dev/null || true' EXIT
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$n" ] && break; sleep 0.1; done
export DISPLAY=":$n"
# One llvmpipe thread per rank: two ranks of two threads each on two cores, with MPI's busy
# polling, starve each other for minutes.
export LP_NUM_THREADS=1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# check NAME VOLUME [render options...]: export, render ours, pvbatch on 1 and 2 ranks, compare
# (MAX_MEAN: the largest mean difference from ours allowed, default 0.05).
check() {
  local name="$1"
  shift
  "$tfstudio" export-paraview "$@" --size 192x192 -o "$work/$name.py" > "$work/$name.export.log"
  "$tfstudio" render "$@" --size 192x192 -o "$work/$name-tfstudio.png" > /dev/null
  timeout 120 pvbatch "$work/$name.py" "$work/$name-paraview-1.png" > "$work/$name.pv1.log" 2>&1 ||
    { cat "$work/$name.pv1.log"; fail "$name: pvbatch failed"; return; }
  timeout 120 mpiexec -n 2 pvbatch "$work/$name.py" "$work/$name-paraview-2.png" \
    > "$work/$name.pv2.log" 2>&1 || { cat "$work/$name.pv2.log"; fail "$name: mpiexec -n 2 pvbatch failed"; return; }
  local ranks ours
  ranks=$("$probe" --compare "$work/$name-paraview-1.png" "$work/$name-paraview-2.png")
  ours=$("$probe" --compare "$work/$name-tfstudio.png" "$work/$name-paraview-1.png")
  echo "$name: 1 vs 2 ranks: mean |diff| and silhouette overlap $ranks; TF Studio vs ParaView: $ours"
  awk -v r="$ranks" 'BEGIN { split(r, a, " "); exit !(a[1] <= 1.0 / 255.0) }' ||
    fail "$name: the 1- and 2-rank images differ by more than 1/255 mean ($ranks)"
  awk -v r="$ours" -v m="${MAX_MEAN:-0.05}" 'BEGIN { split(r, a, " "); exit !(a[1] <= m && a[2] >= 0.95) }' ||
    fail "$name: ParaView's image is not our view (mean diff, silhouette overlap: $ours)"
}

# Marschner-Lobb 128^3 through ParaView's NRRD reader: a detached header over the raw voxels.
"$tfstudio" export-paraview synthetic:marschner-lobb:128 -o "$work/ml-synthetic.py" > /dev/null
grep -q "ImageReader" "$work/ml-synthetic.py" || fail "a synthetic volume is read from its raw copy"
cat > "$work/ml.nhdr" << 'NRRD'
NRRD0004
type: uint8
dimension: 3
sizes: 128 128 128
encoding: raw
data file: ml-synthetic.raw
NRRD
check ml "$work/ml.nhdr" --tf "$src/resources/presets/marschner-lobb-band.json"
# Zoomed and turned: ParaView resets a new view's camera to fit the data on its first render,
# which a zoom of 1 hides. Close up, ParaView's softer band TF (its 1D TF textures) differs more
# (measured 0.079 mean) while the silhouette still agrees.
MAX_MEAN=0.1 check ml-zoomed "$work/ml.nhdr" --tf "$src/resources/presets/marschner-lobb-band.json" \
  --zoom 1.7 --azimuth -50 --elevation 35 --projection orthographic
grep -q "OpenDataFile" "$work/ml.py" || fail "an NRRD file is opened with ParaView's reader"

# Classification by gradient (docs/contract.md §6) on a linear ramp v = 4 i along x, spacing 0.5:
# g = 8 per mm everywhere inside. A 2D rectangle that holds g = 8 shows the ramp in ParaView as in
# TF Studio, on one rank and two; one that misses it shows nothing; a gradient-opacity curve that
# is 1 at g = 8 keeps the inside, one that is 0 there leaves only the faces along x (where both
# difference one-sidedly).
python3 - "$work" << 'PY'
import struct, sys
n = 32
with open(sys.argv[1] + "/ramp.raw", "wb") as f:
    f.write(struct.pack("<%df" % n, *[4.0 * i for i in range(n)]) * (n * n))
with open(sys.argv[1] + "/ramp.nhdr", "w") as f:
    f.write("NRRD0004\ntype: float\ndimension: 3\nsizes: 32 32 32\nspacings: 0.5 1 1\n"
            "encoding: raw\nendian: little\ndata file: ramp.raw\n")
PY
ramp_tf() {  # ramp_tf NAME OPACITY EXTRA_JSON
  printf '{"format": "tfstudio.transfer-function", "version": 2, "name": "%s", "space": "data",
 "color": [{"x": 0, "rgb": [1, 0.6, 0.3]}], "opacity": [{"x": 0, "alpha": %s}], %s}\n' \
    "$1" "$2" "$3" > "$work/$1.json"
}
ramp_tf ramp-2d-in 0 '"widgets": [{"type": "rectangle", "v0": 0, "v1": 124, "g0": 6, "g1": 10, "rgb": [1, 0.6, 0.3], "alpha": 0.3}]'
ramp_tf ramp-2d-out 0 '"widgets": [{"type": "rectangle", "v0": 0, "v1": 124, "g0": 9, "g1": 13, "rgb": [1, 0.6, 0.3], "alpha": 0.3}]'
ramp_tf ramp-gamma-in 0.3 '"gradientOpacity": [{"g": 8.5, "factor": 1}, {"g": 8.6, "factor": 0}]'
ramp_tf ramp-gamma-out 0.3 '"gradientOpacity": [{"g": 7.4, "factor": 1}, {"g": 7.5, "factor": 0}]'
check ramp-2d-in "$work/ramp.nhdr" --tf "$work/ramp-2d-in.json"
grep -q "UseTransfer2D = 1" "$work/ramp-2d-in.py" || fail "the 2D widgets are not switched on"
# one_rank NAME: export and render on one process, looking down z (the faces along x edge-on).
one_rank() {
  local view=(--size 96x96 --azimuth 0 --elevation 0)
  "$tfstudio" export-paraview "$work/ramp.nhdr" --tf "$work/$1.json" "${view[@]}" -o "$work/$1.py" \
    > "$work/$1.export.log" 2>&1
  "$tfstudio" render "$work/ramp.nhdr" --tf "$work/$1.json" "${view[@]}" -o "$work/$1-tfstudio.png" \
    > /dev/null
  timeout 120 pvbatch "$work/$1.py" "$work/$1-paraview-1.png" > "$work/$1.pv1.log" 2>&1 ||
    { cat "$work/$1.pv1.log"; fail "$1: pvbatch failed"; }
}
centre_red() { "$probe" "$1" 48 48 | cut -d' ' -f5; }  # "W H CHANNELS TYPE R G B [A]"
for name in ramp-2d-out ramp-gamma-in ramp-gamma-out; do
  one_rank "$name"
  pv=$(centre_red "$work/$name-paraview-1.png")
  ours=$(centre_red "$work/$name-tfstudio.png")
  echo "$name: the centre pixel's red, TF Studio $ours, ParaView $pv"
  case "$name" in
    *-in) want='a > 0.9 && b > 0.9' ;;
    *) want='a == 0 && b == 0' ;;
  esac
  awk -v a="$ours" -v b="$pv" "BEGIN { exit !($want) }" ||
    fail "$name: the centre pixel is $ours here and $pv in ParaView (expected $want)"
done

head_ct="${TFS_SAMPLES_DIR:-}/cranium/main.plist"
if [ -f "$head_ct" ]; then
  check head-ct "$head_ct" --tf "$src/resources/presets/ct-skin-bone.json" --view anterior
  check head-ct-left "$head_ct" --tf "$src/resources/presets/ct-bone.json" --view left \
    --projection orthographic --shading off
  # A scene (DICOM series through our reader, a raw copy for ParaView), zoomed and oblique.
  if [ -d "${TFS_SAMPLES_DIR}/cranium" ]; then
    check head-ct-scene --scene "$src/docs/scenes/head-ct-bone-oblique.scene.json" --background 0,0,0
  fi
  # Shadows as VTK's volumetric scattering: ParaView's image is nearer ours with shadows than
  # ours without them, from the same light.
  lit=(--scene "$src/docs/scenes/head-ct-bone-shadows.scene.json" --shading off --size 160x160)
  "$tfstudio" export-paraview "${lit[@]}" -o "$work/head-lit.py" > "$work/head-lit.export.log" 2>&1
  for line in "VolumetricScatteringBlending = 2.0" "GlobalIlluminationReach = 1.0" \
    "light.Type = 'Directional'"; do
    grep -qF "$line" "$work/head-lit.py" || fail "shadows as scattering: no \"$line\" in the script"
  done
  "$tfstudio" render "${lit[@]}" -o "$work/head-lit-tfstudio.png" > /dev/null
  "$tfstudio" render "${lit[@]}" --shadows off -o "$work/head-unlit-tfstudio.png" > /dev/null
  if timeout 120 pvbatch "$work/head-lit.py" "$work/head-lit-paraview-1.png" > "$work/head-lit.pv1.log" 2>&1; then
    with=$("$probe" --compare "$work/head-lit-tfstudio.png" "$work/head-lit-paraview-1.png" | cut -d' ' -f1)
    without=$("$probe" --compare "$work/head-unlit-tfstudio.png" "$work/head-lit-paraview-1.png" | cut -d' ' -f1)
    echo "head-lit: ParaView's scattering against ours: with shadows $with, without $without (mean |diff|)"
    awk -v a="$with" -v b="$without" 'BEGIN { exit !(a < 0.7 * b) }' ||
      fail "head-lit: ParaView's scattering is not nearer our shadows ($with) than our unlit image ($without)"
  else
    cat "$work/head-lit.pv1.log"
    fail "head-lit: pvbatch failed"
  fi
else
  echo "note: no head CT sample ($head_ct); its cases were not run"
fi

# Bad input: the script is not written when the volume cannot be read.
if "$tfstudio" export-paraview "$work/missing.nrrd" -o "$work/missing.py" 2> "$work/missing.err"; then
  fail "a missing volume was exported"
fi
[ ! -e "$work/missing.py" ] || fail "a script was written for a missing volume"
grep -q "missing.nrrd" "$work/missing.err" || fail "the error names the file: $(cat "$work/missing.err")"

if [ "$failures" -gt 0 ]; then
  echo "$failures failure(s); images in $work"
  exit 1
fi
echo "ParaView hand-off: all cases passed (images in $work)"
