#!/usr/bin/env bash
# Installs, idempotently, every Debian package rbcvr builds, tests or runs with,
# and the web page's npm packages (web/package-lock.json).
# Safe to run again: it only calls apt-get when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  verilator yosys gtkwave lcov
  z3 boolector
  libopenmpi-dev openmpi-bin
  clang-14 libclang-rt-14-dev
  libglm-dev libnifti2-dev zlib1g-dev libstb-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  python3-matplotlib
  mricron-data
  chromium nodejs npm
)

missing=()
for p in "${packages[@]}"; do
  # A nodejs from elsewhere (NodeSource) provides npm itself, and conflicts with Debian's.
  if [ "$p" = npm ] && command -v npm >/dev/null; then continue; fi
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
else
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The web page's libraries and its browser test's driver (docs/view.md), pinned
# by web/package-lock.json. npm ci runs only when web/node_modules does not hold
# exactly that lock file's packages, so a second setup needs no network. No
# browser is downloaded: the test drives Debian's chromium.
web="$(cd "$(dirname "$0")/.." && pwd)/web"
if ! cmp -s "$web/package-lock.json" "$web/node_modules/.rbcvr-installed-lock"; then
  echo "setup: npm ci in $web"
  (cd "$web" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --prefer-offline)
  cp "$web/package-lock.json" "$web/node_modules/.rbcvr-installed-lock"
else
  echo "setup: web/node_modules matches web/package-lock.json"
fi
