#!/usr/bin/env bash
# Installs every Debian/Ubuntu package that raylab's build and tests need, and nothing else.
# Idempotent: packages already installed are left alone, and nothing is fetched when none is
# missing. Works as root or, for other users, through sudo. Says what it installs.
#
#   ./setup.sh           install what is missing
#   ./setup.sh --list    print the packages and whether each is installed; change nothing
set -euo pipefail

# Each package, with why raylab needs it.
packages=(
  cmake                 # the build (>= 3.25: presets and workflows)
  make                  # CMake's generator
  g++                   # the compiler (g++ 12 on Debian 12)
  pkg-config            # finds libraries for CMake
  libopenimageio-dev    # PNG/EXR/JPEG/TIFF I/O and the image comparison (OpenImageIO 2.4)
  libfmt-dev            # formatting
  libcli11-dev          # the command line
  nlohmann-json3-dev    # JSON reports
  libtomlplusplus-dev   # scenes and manifests (TOML)
  catch2                # unit tests (Catch2 v2)
  netpbm                # the independent oracle for PPM files in the tests
  clang                 # the fuzzers (libFuzzer needs clang)
  libclang-rt-14-dev    # libFuzzer and the sanitizer runtimes for clang
)

names=()
for entry in "${packages[@]}"; do names+=("${entry%% *}"); done

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
  echo "setup.sh: this machine has no apt-get/dpkg (not Debian or Ubuntu)." >&2
  echo "Install these packages (or your system's equivalents) by hand: ${names[*]}" >&2
  exit 1
fi

missing=()
for name in "${names[@]}"; do
  if installed "$name"; then
    [ "${1:-}" = "--list" ] && echo "  installed  $name"
  else
    [ "${1:-}" = "--list" ] && echo "  missing    $name"
    missing+=("$name")
  fi
done
[ "${1:-}" = "--list" ] && exit 0

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup.sh: all ${#names[@]} packages raylab needs are installed; nothing to do."
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  if ! command -v sudo >/dev/null 2>&1; then
    echo "setup.sh: ${#missing[@]} packages are missing and you are not root; there is no sudo." >&2
    echo "As root, run: apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
  as_root=(sudo)
fi

echo "setup.sh: installing ${#missing[@]} of ${#names[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -q
"${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
echo "setup.sh: done; every package raylab needs is installed."
