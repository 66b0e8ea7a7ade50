#!/usr/bin/env bash
# Installs every Debian 12 package that tessera's build, app and tests need. Idempotent; uses apt only.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config git
  libglfw3-dev libglm-dev libopenmesh-dev libembree-dev libeigen3-dev
  libosmesa6-dev libegl-dev libgl-dev libgles-dev libegl1-mesa-dev libgl1-mesa-dri mesa-utils
  libegl-mesa0 libglx-mesa0 libgbm1  # Mesa vendor libraries for glvnd: --no-install-recommends would skip them
  libimgui-dev libstb-dev libhidapi-dev
  gemmi-dev tao-pegtl-dev zlib1g-dev
  nlohmann-json3-dev libcli11-dev python3-glad
  libgtest-dev libgmock-dev libbenchmark-dev
  libcgal-dev  # bench_cgal_compare only (-DTESSERA_BENCH_CGAL=ON): the relaxation side by side
  libopenvdb-dev  # bench_openvdb_remesh only (-DTESSERA_BENCH_OPENVDB=ON): the quad remeshing side by side
  glslang-tools xvfb xauth xdotool ccache
  python3 python3-numpy python3-mdanalysis python3-gemmi python3-vtk9
  python3-pymol  # tests: the PyMOL pathline export is run in PyMOL (tests/scripts/pymol_cgo_count.py)
  dssp  # mkdssp: regenerates tests/unit/mol_struct/data/*.dssp.txt (not needed to run the tests)
  clang libclang-rt-14-dev
  libnifti2-dev libteem-dev libzip-dev  # dti: NIfTI (nifticlib), NRRD (teem), TRX track archives (libzip)
  python3-dipy python3-nibabel  # tests: dipy is the oracle for tensor fits and deterministic tracking
  libopenmpi-dev openmpi-bin  # mpirun -n N tessera mol pathlines (frame blocks per rank) and its test
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
