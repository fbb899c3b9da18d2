#!/usr/bin/env bash
# Regenerates every shipped scalar field: worlds/fields/<name>/{field.png, eval.png} from its
# shape.yaml with `zumotwin field`. Usage: scripts/make-fields.sh [BUILD_DIR] (default build).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
exe="$build/zumotwin"
if [[ ! -x "$exe" ]]; then
  echo "make-fields.sh: $exe not found; build first (cmake --build $build --target zumotwin)" >&2
  exit 1
fi
cd "$root"
for shape in worlds/fields/*/shape.yaml; do
  dir="$(dirname "$shape")"
  "$exe" field "$shape" --out "$dir"
done
