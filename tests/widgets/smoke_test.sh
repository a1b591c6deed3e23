#!/bin/bash
# Smoke test of the real desktop application: start `walklab` with no command under xvfb-run,
# wait for its window, take a screenshot of the screen and check that it shows something.
# usage: smoke_test.sh WALKLAB SCREENSHOT.png
set -euo pipefail
walklab=$1
shot=$2
rm -f "$shot"
unset QT_QPA_PLATFORM
# One retry: once in some hundred runs under ctest -j 2 it failed within a second, before any
# log (the virtual X server's start, as far as could be told); a second failure is a failure.
shoot() {
xvfb-run -a -s "-screen 0 1600x1000x24" bash -c '
  walklab=$1; shot=$2
  "$walklab" > "$shot.log" 2>&1 &
  pid=$!
  # The window is up once the X tree has a WalkLab window; then let it walk a little.
  for i in $(seq 1 100); do
    if xwininfo -root -tree 2>/dev/null | grep -q "WalkLab"; then break; fi
    kill -0 $pid 2>/dev/null || { echo "walklab exited early:"; cat "$shot.log"; exit 1; }
    sleep 0.1
  done
  sleep 3
  kill -0 $pid 2>/dev/null || { echo "walklab exited early:"; cat "$shot.log"; exit 1; }
  import -window root "$shot"
  kill $pid
  wait $pid || true
' bash "$walklab" "$shot"
}
if ! shoot; then
  echo "smoke test: the first attempt failed (above); once more"
  rm -f "$shot"
  shoot
fi
test -s "$shot" || { echo "no screenshot"; exit 1; }
colours=$(identify -format "%k" "$shot")
echo "screenshot $shot: $(identify -format "%wx%h" "$shot"), $colours colours"
[ "$colours" -gt 200 ] || { echo "the screenshot is nearly blank"; exit 1; }
