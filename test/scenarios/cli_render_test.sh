#!/usr/bin/env bash
# End-to-end rendering through the aerobull command, with no display: a scenario to MP4 (what
# ffprobe reports), PNG frames, a still, and clear errors for what cannot work.
# Usage: cli_render_test.sh AEROBULL_BINARY SOURCE_DIR
set -u
bin=$1 src=$2
data=$src/test/scenarios/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unset DISPLAY WAYLAND_DISPLAY
pass=0 fail=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() { echo "FAIL $1"; fail=$((fail + 1)); }

# short_push.yaml lasts 2 + 7 s: at 10 fps of sim time that is 90 frames (+-1 for the frame
# at t = 0 and the last step's rounding)
duration_s=9 fps=10 w=320 h=240
"$bin" run "$data/short_push.yaml" --out "$tmp/run" --no-plots --video "$tmp/run.mp4" \
  --width $w --height $h --fps $fps --frames "$tmp/frames" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && ok "run with --video exits 0 without a display" || { bad "run --video exit $rc"; cat "$tmp/e"; }
probe=$(ffprobe -v error -select_streams v:0 -count_frames \
  -show_entries stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 "$tmp/run.mp4")
IFS=, read -r codec width height pix_fmt frames <<<"$probe"
[[ $codec == h264 && $pix_fmt == yuv420p ]] && ok "H.264 yuv420p" || bad "codec/pix_fmt: $probe"
[[ $width == "$w" && $height == "$h" ]] && ok "requested resolution" || bad "resolution: $probe"
expected=$((duration_s * fps))
((frames >= expected - 1 && frames <= expected + 1)) && ok "frame count $frames = duration x fps (+-1)" \
  || bad "frame count $frames, expected $expected +-1"
pngs=$(ls "$tmp/frames" | grep -c '\.png$')
[[ $pngs == "$frames" ]] && ok "one PNG per video frame ($pngs)" || bad "$pngs PNGs for $frames frames"

# filming never changes the run: the time series with and without a video (through the PNG
# path above and through the encoder's zero-copy path) are byte-identical
"$bin" run "$data/short_push.yaml" --out "$tmp/plain" --no-plots >"$tmp/o" 2>"$tmp/e"
# (this one a 3x time-lapse: a third of the frames, played at the same fps)
"$bin" run "$data/short_push.yaml" --out "$tmp/video" --no-plots --video "$tmp/video.mp4" \
  --width $w --height $h --fps $fps --speed 3 >"$tmp/o" 2>"$tmp/e"
cmp -s "$tmp/plain/timeseries.csv" "$tmp/run/timeseries.csv" &&
  cmp -s "$tmp/plain/timeseries.csv" "$tmp/video/timeseries.csv" &&
  ok "timeseries.csv byte-identical with and without --video" ||
  bad "--video changed timeseries.csv"
frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames \
  -of csv=p=0 "$tmp/video.mp4")
expected=$((duration_s * fps / 3))
((frames >= expected - 1 && frames <= expected + 1)) && ok "--speed 3: $frames frames (duration x fps / 3)" \
  || bad "--speed 3: $frames frames, expected $expected +-1"
"$bin" run "$data/short_push.yaml" --out "$tmp/run3" --video "$tmp/x.mp4" --speed 0 >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc != 0 && ! -e $tmp/x.mp4 ]] && grep -q -- "--speed" "$tmp/e" && ok "--speed 0 refused, naming the option (exit $rc)" \
  || { bad "--speed 0 exit $rc"; cat "$tmp/e"; }

# a still at t = 3 s
"$bin" render "$data/short_push.yaml" --at 3 --png "$tmp/still.png" >"$tmp/o" 2>"$tmp/e"; rc=$?
magic=$(head -c 8 "$tmp/still.png" 2>/dev/null | od -An -tx1 | tr -d ' \n')
[[ $rc == 0 && $magic == 89504e470d0a1a0a ]] && ok "render --at writes a PNG" \
  || { bad "render --at exit $rc, magic '$magic'"; cat "$tmp/e"; }

# two views side by side in one still; an unknown view is refused with the valid names
"$bin" render "$data/short_push.yaml" --at 3 --png "$tmp/two.png" --camera tracking,side \
  --width $((2 * w)) --height $h >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 && -s $tmp/two.png ]] && ok "render --camera tracking,side writes a PNG" \
  || { bad "render with two views exit $rc"; cat "$tmp/e"; }
"$bin" render "$data/short_push.yaml" --at 3 --png "$tmp/bad.png" --camera tracking,nosuch \
  >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc != 0 && ! -e $tmp/bad.png ]] && grep -q "nosuch.*valid --camera values: .*tracking" "$tmp/e" &&
  ok "unknown second view: refused with the valid names (exit $rc)" || { bad "unknown view exit $rc"; cat "$tmp/e"; }

# a camera the model lacks or that does not parse is invalid input (exit 2), for run --video
# (found at the first step, nothing written) as for render
for cam in nosuch track:nobody free:1,2; do
  "$bin" run "$data/short_push.yaml" --out "$tmp/badcam" --no-plots --video "$tmp/badcam.mp4" \
    --width 64 --height 48 --camera "$cam" >"$tmp/o" 2>"$tmp/e"; rc=$?
  [[ $rc == 2 && $(wc -l <"$tmp/e") == 1 && ! -e $tmp/badcam && ! -e $tmp/badcam.mp4 ]] &&
    grep -q -- "--camera" "$tmp/e" && ok "run --video --camera $cam: exit 2, one line, nothing written" ||
    { bad "run --camera $cam (rc $rc)"; cat "$tmp/e"; }
  "$bin" render "$data/short_push.yaml" --at 1 --png "$tmp/badcam.png" --camera "$cam" >"$tmp/o" 2>"$tmp/e"; rc=$?
  [[ $rc == 2 && $(wc -l <"$tmp/e") == 1 && ! -e $tmp/badcam.png ]] && grep -q -- "--camera" "$tmp/e" &&
    ok "render --camera $cam: exit 2, one line" || { bad "render --camera $cam (rc $rc)"; cat "$tmp/e"; }
done
# a folder as the video or the still: said before anything runs
"$bin" run "$data/short_push.yaml" --out "$tmp/dirvideo" --no-plots --video "$tmp" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 2 && ! -e $tmp/dirvideo ]] && grep -qx -- "--video: $tmp is a directory (allowed: an MP4 file path)" "$tmp/e" &&
  ok "run --video FOLDER: exit 2, says it is a directory" || { bad "run --video FOLDER (rc $rc)"; cat "$tmp/e"; }
"$bin" render "$data/short_push.yaml" --at 1 --png "$tmp" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 2 ]] && grep -qx -- "--png: $tmp is a directory (allowed: a PNG file path)" "$tmp/e" &&
  ok "render --png FOLDER: exit 2, says it is a directory" || { bad "render --png FOLDER (rc $rc)"; cat "$tmp/e"; }

# errors: an unwritable video path, a time past the scenario's end; one line, no output
"$bin" run "$data/short_push.yaml" --out "$tmp/run2" --no-plots --video /nonexistent/dir/x.mp4 \
  >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc != 0 ]] && grep -q "/nonexistent/dir" "$tmp/e" && ok "unwritable video path: clear error (exit $rc)" \
  || { bad "unwritable video path exit $rc"; cat "$tmp/e"; }
"$bin" render "$data/short_push.yaml" --at 99 --png "$tmp/late.png" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 2 && ! -e $tmp/late.png && $(wc -l <"$tmp/e") == 1 ]] && ok "render past the end: exit 2, one line" \
  || { bad "render past the end exit $rc"; cat "$tmp/e"; }

echo "$pass passed, $fail failed"
[[ $fail == 0 ]]
