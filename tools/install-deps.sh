#!/usr/bin/env bash
# Installs the Debian 12 packages Strata needs to build, test and run, and only those missing.
# Idempotent and quiet when everything is present, so `make run` / `make test` can call it every time.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache git
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-qpa-plugins
  libglm-dev libepoxy-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libopenimageio-dev libopencolorio-dev
  libdeflate-dev libtinygltf-dev libmeshoptimizer-dev libopenvdb-dev libopenvdb-tools libboost-iostreams-dev
  libgtest-dev libbenchmark-dev assimp-utils
  clang-14 libclang-rt-14-dev llvm-14
  xvfb xauth fonts-dejavu-core
  desktop-file-utils shared-mime-info file
)

# Node.js runs the Khronos glTF validator of the export tests: Debian's, unless the machine has one.
command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
# The glTF validator, pinned by tools/gltf-validator/package-lock.json, into tools/gltf-validator/node_modules.
# Only the export tests need it: without a network the build goes on, and those tests say it is missing.
# The stamp is written after a whole install, so an interrupted one is done again.
install_validator() {
  local dir
  dir="$(dirname "$0")/gltf-validator"
  [ -f "$dir/node_modules/.strata-installed" ] && return 0
  echo "strata: installing the Khronos glTF validator (npm ci in $dir)"
  if (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error); then
    touch "$dir/node_modules/.strata-installed"
  else
    echo "strata: warning: the glTF validator could not be installed (no network?); the glTF export tests will fail" >&2
  fi
}
if [ ${#missing[@]} -eq 0 ]; then
  install_validator
  exit 0
fi

echo "strata: installing missing Debian packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "strata: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_validator
