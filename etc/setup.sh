#!/bin/bash
#------------------------------------------------------------------------------
# spheroidFoam set-up: turns a fresh Debian 12 machine into one that builds
# and runs this project. Idempotent: a second run checks and returns.
#
#   1. Installs the Debian packages that are missing (as root, or with sudo).
#   2. Obtains the headers, wmake and bin/tools of OpenFOAM ESI v1912 from
#      Debian's source package of the installed `openfoam` (deb-src entry of
#      its own), unpacks it into a cache outside the repository, builds
#      wmake's own tools and the lnInclude directories. Nothing of OpenFOAM is
#      compiled: our code links Debian's libraries in /usr/lib.
#
# Environment:
#   SPHEROIDFOAM_CACHE   cache directory   (default: $HOME/.cache/spheroidFoam)
#   SPHEROIDFOAM_NO_INSTALL=1   only check, never call apt-get
#   SPHEROIDFOAM_REQUIRE  extra Debian packages to require (space separated)
#------------------------------------------------------------------------------
set -euo pipefail

projectDir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)"
cacheDir="${SPHEROIDFOAM_CACHE:-$HOME/.cache/spheroidFoam}"
ofVersion=v1912
ofTree="$cacheDir/OpenFOAM-$ofVersion"
stamp="$ofTree/.spheroidFoam-ready"

# Debian packages: name, and what needs it (for the message when missing)
packages=(
    openfoam        # ESI v1912 binaries and libraries (/usr/lib)
    g++ make cmake flex dpkg-dev bzip2 xz-utils
    gmsh            # channel meshes
    python3-gmsh python3-numpy  # bin/spheroidChannelFromCAD (gmsh Python API, CAD import)
    occt-draw       # tests: IGES and named-face STEP files written by OpenCASCADE
    libeigen3-dev   # DPD core
    openmpi-bin libopenmpi-dev
    libgtest-dev    # unit tests
    libnlopt-cxx-dev  # fits of the discrepancy workflow
    libopencv-dev   # image pipeline (camera frames to strain)
    gnuplot-nox     # plots
    paraview python3-paraview xvfb  # headless pictures (pvbatch)
    ${SPHEROIDFOAM_REQUIRE:-}
)

say()  { echo "setup: $*"; }
fail() { echo "setup: ERROR: $*" 1>&2; exit 1; }

missingPackages() {
    local p missing=()
    for p in "${packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" \
            || missing+=("$p")
    done
    echo "${missing[@]:-}"
}

asRoot() {
    if [ "$(id -u)" = 0 ]; then "$@"
    elif command -v sudo >/dev/null; then sudo "$@"
    else return 1
    fi
}

#- 1. Debian packages ---------------------------------------------------------
missing="$(missingPackages)"
if [ -n "$missing" ]; then
    manual="apt-get update && apt-get install -y --no-install-recommends $missing"
    [ "${SPHEROIDFOAM_NO_INSTALL:-0}" = 1 ] && \
        fail "missing Debian packages: $missing
  install them by hand (as root):  $manual"
    say "installing missing Debian packages: $missing"
    export DEBIAN_FRONTEND=noninteractive
    if ! asRoot apt-get update -q >/dev/null 2>&1 \
    || ! asRoot apt-get install -y -q --no-install-recommends $missing >/dev/null
    then
        fail "could not install: $missing
  (no network to the Debian archive, or no root rights?)
  install them by hand (as root):  $manual"
    fi
    missing="$(missingPackages)"
    [ -z "$missing" ] || fail "still missing after apt-get: $missing"
fi

#- 2. OpenFOAM v1912 source tree (headers, wmake, RunFunctions) --------------
if [ -f "$stamp" ]; then
    exit 0
fi

debVersion="$(dpkg-query -W -f='${source:Version}' openfoam)"
case "$debVersion" in
    1912.*) ;;
    *) fail "Debian's openfoam is version $debVersion; spheroidFoam targets v1912 (1912.*)";;
esac

srcList=/etc/apt/sources.list.d/spheroidfoam-src.sources
if ! apt-cache showsrc openfoam 2>/dev/null | grep -q "^Version: $debVersion"; then
    if [ ! -f "$srcList" ]; then
        say "adding a deb-src entry: $srcList"
        codename="$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")"
        asRoot tee "$srcList" >/dev/null <<EOF || fail "cannot write $srcList (root needed)"
# Added by spheroidFoam's etc/setup.sh: Debian source packages, for the
# OpenFOAM headers and wmake of the installed openfoam package.
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $codename
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
    fi
    asRoot apt-get update -q >/dev/null 2>&1 || true
    apt-cache showsrc openfoam 2>/dev/null | grep -q "^Version: $debVersion" \
        || fail "the source package openfoam $debVersion is not available from apt
  check the deb-src entry in $srcList and the network, then:
  apt-get update && apt-get source --download-only openfoam=$debVersion"
fi

downloadDir="$cacheDir/download"
mkdir -p "$downloadDir"
dsc="$downloadDir/openfoam_${debVersion#*:}.dsc"
if [ ! -f "$dsc" ]; then
    say "downloading Debian's source package openfoam $debVersion"
    (cd "$downloadDir" && apt-get source --download-only -q "openfoam=$debVersion" \
        >/dev/null 2>&1) \
        || fail "apt-get source --download-only openfoam=$debVersion failed
  (network to the Debian archive?) run it by hand in $downloadDir"
fi

say "unpacking into $ofTree"
rm -rf "$ofTree" "$ofTree.tmp"
dpkg-source -x --no-check "$dsc" "$ofTree.tmp" >/dev/null \
    || fail "dpkg-source -x $dsc failed"
mv "$ofTree.tmp" "$ofTree"

say "building wmake's tools and lnInclude directories"
(
    set +eu
    # shellcheck disable=SC1091
    . "$projectDir/etc/bashrc" || exit 1
    set -e
    "$WM_DIR/src/Allmake" >/dev/null
    # Every library folder of the tree gets its lnInclude: cheap (symlinks)
    # and it spares us tracking which headers include which.
    find "$WM_PROJECT_DIR/src" -type d -name Make | while read -r makeDir; do
        wmakeLnInclude -u "${makeDir%/Make}" >/dev/null 2>&1 || true
    done
) || fail "building wmake tools in $ofTree failed"

for need in src/finiteVolume/lnInclude/fvCFD.H src/OpenFOAM/lnInclude/label.H \
            bin/tools/RunFunctions wmake/wmake; do
    [ -e "$ofTree/$need" ] || fail "$ofTree/$need is missing after set-up"
done
touch "$stamp"
say "ready: OpenFOAM $ofVersion tree in $ofTree"
