#!/usr/bin/env bash
# Hostile input, round 3 (docs/robustness.md): one check per class of failure. Generated
# scripts never run a file name; outputs never replace a device; every number is checked where
# it enters; orientation matrices, float data and TF positions at the limits; limits stated.
set -u
bin="$1"
out="$2"
src="$3"
probe="$4"
rm -rf "$out"
mkdir -p "$out"
fails=0
pass=0
ml="synthetic:marschner-lobb:16"

# shellcheck source=tests/cli/check.sh
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"

# A small NRRD (uint8 ramp) and its header text, for names and orientations.
nrrd() {  # nrrd PATH [EXTRA HEADER LINES]
  local path="$1"
  shift
  python3 - "$path" "$@" <<'PY'
import sys
path, extra = sys.argv[1], sys.argv[2:]
head = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 8 8 8\nencoding: raw\n" + "".join(e + "\n" for e in extra) + "\n"
open(path, "wb").write(head.encode() + bytes((i * 7) % 256 for i in range(512)))
PY
}

# ---- 1. export-paraview: every string a literal, every number finite ----
nrrd "$out/plain.nrrd"
check pv_plain 0 "" -- "$bin" export-paraview "$out/plain.nrrd" --size 16x16 -o "$out/plain.py"
i=0
for name in $'new\nline' $'carriage\rreturn' "quote'\"s" 'back\slash\' $'ctl\x01\x1f\x7f' \
  $'emoji\xf0\x9f\x98\x80' $'latin1\xe9\xe8' $'x\nimport os; os.system("touch PWNED") #'; do
  i=$((i + 1))
  nrrd "$out/$name.nrrd"
  hex=$(printf '%s' "$out/$name.nrrd" | od -An -tx1 | tr -d ' \n')
  if "$bin" export-paraview "$out/$name.nrrd" --size 16x16 -o "$out/name$i.py" \
      > "$out/pv$i.log" 2>&1 && python3 "$src/tests/cli/check_pvscript.py" "$out/name$i.py" \
      "$out/plain.py" "$hex"; then
    ok "pv_name_$i: the name is one literal, the statements are the exporter's"
  else
    fail "pv_name_$i: $(cat "$out/pv$i.log")"
  fi
done
# A scene naming that volume (JSON escapes), with a TF name holding a quote and a newline.
printf '%s' '{"format": "tfstudio.scene", "version": 1, "volume": {"path": "new\nline.nrrd"},
  "transferFunction": {"name": "x\u0027\nimport os", "color": [{"x": 0, "rgb": [1, 1, 1]}],
  "opacity": [{"x": 0, "alpha": 0.1}]}}' > "$out/named.scene.json"
hex=$(printf '%s' "$out/"$'new\nline.nrrd' | od -An -tx1 | tr -d ' \n')
if "$bin" export-paraview --scene "$out/named.scene.json" --size 16x16 -o "$out/scene.py" \
    > "$out/pvscene.log" 2>&1 && python3 "$src/tests/cli/check_pvscript.py" "$out/scene.py" \
    "$out/plain.py" "$hex"; then
  ok "pv_scene: a scene's path and TF name go in as literals"
else
  fail "pv_scene: $(cat "$out/pvscene.log")"
fi
if [ -e "$out/PWNED" ] || [ -e PWNED ]; then fail "a script ran a file name"; fi
check pv_missing_folder 2 "does not exist" -- "$bin" export-paraview "$out/plain.nrrd" -o "$out/no/such/x.py"
check pv_onto_folder 2 "is a folder" -- "$bin" export-paraview "$out/plain.nrrd" -o "$out"

# ---- 2. outputs: devices and FIFOs written through, symlinks followed, checked before work ----
check csv_dev_null 0 "" -- "$bin" probe "$ml" --size 8x8 --pixel 4,4 --no-gpu --csv /dev/null
if [ -c /dev/null ]; then ok "/dev/null is still a character device"; else fail "/dev/null was replaced"; fi
check render_dev_null 0 "" -- "$bin" render "$ml" --size 8x8 -o /dev/null.png
rm -f /dev/null.png 2>/dev/null
rm -f "$out/fifo.png" && mkfifo "$out/fifo.png"
(cat "$out/fifo.png" > "$out/from_fifo.png") &
reader=$!
check render_fifo 0 "" -- timeout 60 "$bin" render "$ml" --size 8x8 -o "$out/fifo.png"
wait "$reader"
if [ -p "$out/fifo.png" ] && [ "$(head -c 4 "$out/from_fifo.png" | od -An -c | tr -d ' ')" = "211PNG" ]; then
  ok "the FIFO is still a FIFO and its reader got the PNG"
else
  fail "the FIFO was replaced or its reader got no PNG"
fi
check fifo_no_reader 2 "no process reads" -- timeout 60 "$bin" render "$ml" --size 8x8 -o "$out/fifo.png"
echo old > "$out/target.json"
ln -sf target.json "$out/link.json"
check bench_symlink 0 "" -- "$bin" bench "$ml" --size 8x8 --frames 1 --warmup 0 --json "$out/link.json"
if [ -L "$out/link.json" ] && grep -q median_ms "$out/target.json"; then
  ok "a symlink stays a link; the file it names is replaced"
else
  fail "the symlink was replaced"
fi
check bench_json_missing_folder 2 "does not exist" -- "$bin" bench "$ml" --size 8x8 --frames 1 --json "$out/no/such/b.json"
check probe_csv_folder 2 "is a folder" -- "$bin" probe "$ml" --size 8x8 --pixel 1,1 --csv "$out"

# ---- 3. singular or non-finite orientation matrices: the voxel frame, with a warning ----
nrrd "$out/parallel.nrrd" "space: left-posterior-superior" "space directions: (1,0,0) (1,0,0) (0,0,1)" "space origin: (0,0,0)"
nrrd "$out/antiparallel.nrrd" "space: left-posterior-superior" "space directions: (1,0,0) (-1,0,0) (0,0,1)" "space origin: (0,0,0)"
check render_unoriented 0 "" -- "$bin" render "$out/plain.nrrd" --size 16x16 -o "$out/plain.exr"
for kind in parallel antiparallel; do
  check "probe_$kind" 0 "orientation matrix is singular" -- "$bin" probe "$out/$kind.nrrd" --size 16x16 --pixel 8,8
  check "render_$kind" 0 "voxel frame" -- "$bin" render "$out/$kind.nrrd" --size 16x16 -o "$out/$kind.exr"
  a=$("$probe" "$out/$kind.exr" 8 8 | awk '{print $8}')
  b=$("$probe" "$out/plain.exr" 8 8 | awk '{print $8}')
  if [ -n "$a" ] && [ "$a" = "$b" ] && awk -v a="$a" 'BEGIN { exit !(a > 0) }'; then
    ok "$kind: the same image as the unoriented twin (alpha $a)"
  else
    fail "$kind: alpha ${a:-?} vs the twin's ${b:-?}"
  fi
done
printf 'ObjectType = Image\nNDims = 3\nDimSize = 8 8 8\nElementType = MET_UCHAR\nTransformMatrix = 1 0 0 1 0 0 0 0 1\nElementDataFile = plain.raw\n' > "$out/parallel.mhd"
printf 'ObjectType = Image\nNDims = 3\nDimSize = 8 8 8\nElementType = MET_UCHAR\nTransformMatrix = 1e308 0 0 0 1 0 0 0 1\nElementDataFile = plain.raw\n' > "$out/huge.mhd"
python3 -c "import sys; open(sys.argv[1], 'wb').write(bytes((i * 7) % 256 for i in range(512)))" "$out/plain.raw"
check mhd_parallel 0 "TransformMatrix" -- "$bin" probe "$out/parallel.mhd" --size 16x16 --pixel 8,8
check mhd_huge 0 "" -- "$bin" probe "$out/huge.mhd" --size 16x16 --pixel 8,8
if grep -q "voxel frame\|not finite" "$out/mhd_huge.stderr"; then ok "mhd 1e308: the voxel frame, said so"; else fail "mhd 1e308: $(cat "$out/mhd_huge.stderr")"; fi

# A NIfTI-1 whose sform has parallel first and second columns.
python3 - "$out/parallel.nii" <<'PY'
import struct, sys
hdr = bytearray(348)
struct.pack_into('<i', hdr, 0, 348)
struct.pack_into('<8h', hdr, 40, 3, 8, 8, 8, 1, 1, 1, 1)
struct.pack_into('<hh', hdr, 70, 2, 8)  # uint8
struct.pack_into('<8f', hdr, 76, 1, 1, 1, 1, 0, 0, 0, 0)
struct.pack_into('<ff', hdr, 108, 352.0, 1.0)  # vox_offset, scl_slope
struct.pack_into('<h', hdr, 254, 1)  # sform_code
struct.pack_into('<12f', hdr, 280, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0)
hdr[344:348] = b'n+1\0'
open(sys.argv[1], 'wb').write(bytes(hdr) + bytes(4) + bytes((i * 7) % 256 for i in range(512)))
PY
check nifti_parallel 0 "NIfTI sform: the orientation matrix is singular" -- "$bin" probe "$out/parallel.nii" --size 16x16 --pixel 8,8

# ---- 4. float data near the float limit: the GPU agrees with the CPU model ----
floats() {  # floats PATH A B: 8x8x8 float32, the low half A, the high half B
  python3 -c "import struct, sys; a, b = float(sys.argv[2]), float(sys.argv[3]); open(sys.argv[1], 'wb').write(b''.join(struct.pack('<f', a if i < 256 else b) for i in range(512)))" "$@"
}
printf '{"format": "tfstudio.transfer-function", "version": 1, "name": "r", "space": "normalized", "color": [{"x": 0, "rgb": [1, 1, 1]}], "opacity": [{"x": 0, "alpha": 0.2}, {"x": 1, "alpha": 0.6}]}' > "$out/ramp.json"
for pair in "0 1e38" "-1e38 0" "-1.7e38 1.7e38"; do
  set -- $pair
  floats "$out/f.raw" "$1" "$2"
  name="float_${1}_${2}"
  check "$name" 0 "" -- "$bin" probe "$out/f.raw" --raw-dims 8,8,8 --raw-type float32 --tf "$out/ramp.json" \
    --size 16x16 --pixel 8,8 --no-table
  line=$(grep "pixel (GPU" "$out/$name.stdout")
  cpu=$(grep "pixel (CPU" "$out/$name.stdout" | awk '{print $NF}')
  d=$(printf '%s' "$line" | sed 's/.*max difference \([^)]*\)).*/\1/')
  if awk -v d="$d" -v a="$cpu" 'BEGIN { exit !(d + 0 < 1e-3 && a + 0 > 0.1) }'; then
    ok "$name: GPU = CPU (max difference $d, alpha $cpu)"
  else
    fail "$name: $line / CPU alpha $cpu"
  fi
done
floats "$out/wide.raw" -3e38 3e38
check float_span 2 "more than a 32-bit float holds" -- "$bin" render "$out/wide.raw" --raw-dims 8,8,8 --raw-type float32 -o "$out/x.png"

# ---- 5. TF positions whose span overflows a double ----
printf '{"format": "tfstudio.transfer-function", "version": 1, "name": "w", "space": "data", "color": [{"x": -9e307, "rgb": [1, 1, 1]}, {"x": 9e307, "rgb": [1, 1, 1]}], "opacity": [{"x": -9e307, "alpha": 0.5}, {"x": 9e307, "alpha": 0.5}]}' > "$out/wide.json"
check tf_span 2 "span" -- "$bin" render "$ml" --tf "$out/wide.json" --size 8x8 -o "$out/x.png"

# ---- 6. numbers with an upper bound, the same everywhere ----
check ambient_1e39 2 "--ambient" -- "$bin" render "$ml" --ambient 1e39 --size 8x8 -o "$out/x.png"
check specular_1e300 2 "--specular" -- "$bin" render "$ml" --specular 1e300 --size 8x8 -o "$out/x.png"
printf '{"format": "tfstudio.transfer-function", "version": 1, "name": "s", "color": [{"x": 0, "rgb": [1, 1, 1]}], "opacity": [{"x": 0, "alpha": 0.1}], "shading": {"enabled": true, "ambient": 1e300}}' > "$out/shade.json"
check preset_ambient 2 "shading.ambient: expected a number in \[0, 100\]" -- "$bin" render "$ml" --tf "$out/shade.json" --size 8x8 -o "$out/x.png"
printf 'x\n1\nnan\n0.7\n0.2\n10\n4 0 0 255 1\n0\n4 0 0 0 0\n' > "$out/nan.vp"
check vp_nan 2 "ambient" -- "$bin" render "$ml" --tf "$out/nan.vp" --size 8x8 -o "$out/x.png"
printf 'x\n1\n0.1\n1e39\n0.2\n10\n4 0 0 255 1\n0\n4 0 0 0 0\n' > "$out/big.vp"
check vp_huge 2 "diffuse" -- "$bin" render "$ml" --tf "$out/big.vp" --size 8x8 -o "$out/x.png"
printf '{"format": "tfstudio.scene", "version": 1, "volume": {"path": "%s"}, "render": {"background": [2, 0, 0]}}' "$ml" > "$out/bg.scene.json"
check scene_background 2 "render.background\[0\]: expected a number in \[0, 1\]" -- "$bin" render --scene "$out/bg.scene.json" -o "$out/x.png"

# ---- 8. limits stated up front ----
check size_limit 2 "--size 16384x16384" -- "$bin" render "$ml" --size 16384x16384 -o "$out/x.png"
if [ -n "${ASAN_OPTIONS:-}" ]; then
  # AddressSanitizer reserves terabytes of shadow address space, which ulimit -v forbids.
  ok "size_memory (not run under AddressSanitizer)"
else
  check size_memory 2 "address-space limit" -- bash -c "ulimit -v 1500000; exec \"\$0\" \"\$@\"" \
    "$bin" render "$ml" --size 8192x8192 -o "$out/x.exr"
fi

# ---- 9. file names that are not UTF-8 in every JSON we write ----
nrrd "$out/"$'latin\xe9.nrrd'
check bench_latin1 0 "" -- "$bin" bench "$out/"$'latin\xe9.nrrd' --size 8x8 --frames 1 --warmup 0 --json "$out/latin.json"
if python3 -c "import json, sys; json.load(open(sys.argv[1]))" "$out/latin.json"; then ok "bench.json of a Latin-1 name is JSON"; else fail "bench.json of a Latin-1 name"; fi

# ---- 10. integers and floats that would wrap or overflow ----
check pixel_wrap 2 "--pixel" -- "$bin" probe "$ml" --size 8x8 --pixel 4294967296,0
check pixel_junk 2 "--pixel" -- "$bin" probe "$ml" --size 8x8 --pixel 1,1x
check warmup_huge 2 "--warmup" -- "$bin" bench "$ml" --size 8x8 --warmup 2147483647 --frames 1
check frames_huge 2 "--frames" -- "$bin" bench "$ml" --size 8x8 --frames 99999999999
check azimuth_step_huge 2 "--azimuth-step" -- "$bin" bench "$ml" --size 8x8 --azimuth-step 1e308
check step_junk 2 "--step" -- "$bin" render "$ml" --step 0.5x --size 8x8 -o "$out/x.png"
check zoom_inf 2 "--zoom" -- "$bin" render "$ml" --zoom inf --size 8x8 -o "$out/x.png"
check raw_dims_wrap 2 "--raw-dims" -- "$bin" render "$out/plain.raw" --raw-dims 4294967304,1,1 --raw-type uint8 -o "$out/x.png"

echo "$pass passed, $fails failed"
[ "$fails" -eq 0 ]
