#!/bin/sh
# viewer_node benchmark figures (not a ctest): frame rate and CPU share of the viewer under
# Xvfb + Mesa llvmpipe with the 70-tether rig and the 12-tether Lua model, and what publishing
# a Scene costs the sim with and without a viewer attached.
#   usage: tests/viewer_node/viewer_bench.sh BUILD_DIR [SECONDS]
set -eu
build=${1:?usage: viewer_bench.sh BUILD_DIR [SECONDS]}
secs=${2:-10}
viewer=$build/viewer_node/viewer_node
pub=$build/tests/viewer_node/fake_scene_pub
export SKIP_DEFAULT_XML_FILE=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

run() {  # scene fps-cap domain redraw
  "$pub" --domain "$3" --partition bench$$ --scene "$1" --duration $((secs + 6)) > "$tmp/pub.log" &
  pubpid=$!
  sleep 1
  xvfb-run -a -s "-screen 0 1280x1024x24" "$viewer" --domain "$3" --partition bench$$ \
    --fps "$2" --redraw "$4" --stats --exit-when scene --timeout "$((secs + 2))" > "$tmp/viewer.log" 2>&1 || true
  wait $pubpid
  echo "== scene $1, fps cap $2 (0 = unlimited), redraw $4"
  grep "since then" "$tmp/viewer.log" || cat "$tmp/viewer.log"
  grep "scene write" "$tmp/pub.log"
}
echo "== publisher alone (no viewer), rig"
"$pub" --domain 231 --partition bench$$ --scene rig --duration "$secs" | grep "scene write"
run rig 0 230 always
run rig 30 229 always
run rig 30 226 changes
run lua 0 228 always
run lua 30 227 changes
