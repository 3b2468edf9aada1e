#!/usr/bin/env bash
# Regenerates the README's screenshots: each registered strategy with every overlay on, in
# configs/example.xml at 60 s and configs/cluttered.xml at 120 s, under a virtual X server.
# Strategies not (yet) registered are skipped. Usage: docs/images/make-screenshots.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=$(realpath "${1:-build}/bin/scout")
root=$PWD
# The copies live in a folder of their own under their originals' names, so the title strip
# names the config as a reader knows it; their environment files are named by absolute path.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for strategy in random-walk wall-following random-avoidance direct-quadrants implied-quadrants frontier; do
  for run in "example 60" "cluttered 120"; do
    set -- $run
    # Named as the original's environment is (the file's stem), since the name enters the test
    # seed.
    sed -e "s|<strategy>[^<]*</strategy>|<strategy>$strategy</strategy>|" \
      -e "s|<environment |<environment name=\"$1\" |" \
      -e "s|file=\"environments/|file=\"$root/configs/environments/|" "configs/$1.xml" >"$tmp/$1.xml"
    if ! (cd "$tmp" && "$bin" validate "$1.xml" >/dev/null 2>&1); then
      echo "skipping $strategy: not registered in this build"
      continue 2
    fi
    (cd "$tmp" && xvfb-run -a -s "-screen 0 1280x1024x24" "$bin" view "$1.xml" --overlays all \
      --at "$2" --screenshot "$root/docs/images/$strategy-$1.png")
    echo "docs/images/$strategy-$1.png"
  done
done
