#!/usr/bin/env bash
# Re-renders the README's images with the CLI (headless, no display needed). Run after `make test`.
set -euo pipefail
cd "$(dirname "$0")/.."
strata=build/release/app/strata
out=docs/images
"$strata" render resources/projects/cascades.strata.json -o "$out/cascades.png" --size 640x720
for p in sphere torus terrain; do
  "$strata" render "resources/projects/$p.strata.json" -o "$out/$p.png" --size 420x300
done
"$strata" render resources/projects/cascades.strata.json -o "$out/cascades-normals.png" --size 320x360 \
  --set view.debug=normals
"$strata" render resources/projects/cascades.strata.json -o "$out/cascades-ao.png" --size 320x360 \
  --set view.debug=ao
