#!/bin/bash
# Frame time of the sandbox with the uncertainty fan off and on (issue 14; BENCHMARKS.md,
# "Sandbox uncertainty bands"): paired runs of one binary under Xvfb, each 24 s of
# transient mode on scenes/report_doubts.toml with the radius slider dragged once a second
# so that the fan is recomputed throughout.
#
# Usage: assets/fan_frames.sh [BINARY] [OUTDIR] [PAIRS]
# Needs xvfb, xdotool, imagemagick and python3. The clicks assume the window's default
# 1280x720 layout at one pixel per point (the transient radio, the uncertainty switch and
# the radius slider); the first pair's screenshots (OUTDIR/shot_*.png) show whether they hit.
set -eu
cd "$(dirname "$0")/.."
B=${1:-target/release/tracksteer}
O=${2:-/tmp/fan_frames}
N=${3:-2}
mkdir -p "$O" "${XDG_RUNTIME_DIR:=/tmp/xdg-$(id -u)}"
chmod 700 "$XDG_RUNTIME_DIR"
export DISPLAY=${DISPLAY:-:99} XDG_RUNTIME_DIR
unset WAYLAND_DISPLAY
if ! xdotool getmouselocation >/dev/null 2>&1; then
  setsid nohup Xvfb "$DISPLAY" -screen 0 1600x900x24 -nolisten tcp >/dev/null 2>&1 &
  sleep 2
fi
for i in $(seq 1 "$N"); do
  for cond in off on; do
    TRACKSTEER_FRAME_LOG=$O/${cond}_$i.csv "$B" sandbox scenes/report_doubts.toml >"$O/${cond}_$i.log" 2>&1 &
    P=$!
    sleep 8
    xdotool mousemove 88 138 click 1   # Drive: transient
    sleep 1
    if [ "$cond" = on ]; then
      xdotool mousemove 1033 163 click 1   # Solution: uncertainty
      sleep 0.5
    fi
    if [ "$i" = 1 ]; then import -window root "$O/shot_${cond}.png"; fi
    for k in $(seq 1 24); do
      x=$(( k % 2 == 0 ? 50 : 64 ))
      xdotool mousemove 57 176 mousedown 1   # the radius slider's knob
      sleep 0.15
      xdotool mousemove "$x" 176
      sleep 0.15
      xdotool mouseup 1
      sleep 0.7
    done
    if [ "$i" = 1 ]; then import -window root "$O/shot_${cond}_end.png"; fi
    kill "$P"
    wait "$P" 2>/dev/null || true
  done
done
python3 - "$O"/*.csv <<'EOF'
import csv, statistics, sys
for f in sys.argv[1:]:
    rows = [r for r in csv.DictReader(open(f)) if r["mode"] == "transient"][30:]
    iv = sorted(float(r["interval_ms"]) for r in rows)
    ui = [float(r["ui_ms"]) for r in rows]
    print(f"{f}: {len(iv)} frames, interval median {statistics.median(iv):.1f} ms,"
          f" p95 {iv[int(0.95 * len(iv))]:.1f} ms, layout median {statistics.median(ui):.2f} ms")
EOF
