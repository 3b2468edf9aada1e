#!/usr/bin/env bash
# Regenerates the README's screenshots: each registered strategy with every overlay on, in
# configs/example.xml at 60 s and configs/cluttered.xml at 120 s, under a virtual X server.
# Strategies not (yet) registered are skipped. Usage: docs/images/make-screenshots.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build}/bin/scout
tmp=()
trap 'rm -f "${tmp[@]}"' EXIT
for strategy in random-walk wall-following random-avoidance direct-quadrants implied-quadrants; do
  for run in "example 60" "cluttered 120"; do
    set -- $run
    # A copy beside the original, so its environment file reference still resolves; named as
    # the original's environment is (the file's stem), since the name enters the test seed.
    config=$(mktemp "configs/.screenshot-$1-XXXXXX.xml")
    tmp+=("$config")
    sed -e "s|<strategy>[^<]*</strategy>|<strategy>$strategy</strategy>|" \
      -e "s|<environment |<environment name=\"$1\" |" "configs/$1.xml" >"$config"
    if ! "$bin" validate "$config" >/dev/null 2>&1; then
      echo "skipping $strategy: not registered in this build"
      continue 2
    fi
    xvfb-run -a -s "-screen 0 1280x1024x24" "$bin" view "$config" --overlays all --at "$2" \
      --screenshot "docs/images/$strategy-$1.png"
    echo "docs/images/$strategy-$1.png"
  done
done
