# Shared by the system-test scripts (sourced): expects $scenario and $work to be set.
# Processes started by a script go into pids (killed at exit); fail prints the reason and the
# tail of every log in $work, then exits 1.
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL ($scenario): $*" >&2
  for f in "$work"/*.log; do
    [ -f "$f" ] && { echo "---- $f" >&2; tail -20 "$f" >&2; }
  done
  exit 1
}
# No DEFAULT_FASTRTPS_PROFILES.xml of the working directory may change the tests' QoS.
export SKIP_DEFAULT_XML_FILE=1
