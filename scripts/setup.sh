#!/usr/bin/env bash
# Installs the Debian packages infosched needs to build, test and plot, and
# nothing else. Idempotent: packages already present are skipped, and apt is
# not touched at all when everything is there.
set -euo pipefail

packages=(
  cmake g++ make                 # toolchain
  libeigen3-dev                  # linear algebra (fixed-size hot paths)
  libboost-dev libboost-filesystem-dev  # Boost.DLL plugin loading, Boost.Asio (serve --listen)
  libyaml-cpp-dev                # config files
  libcli11-dev                   # command line
  libnlopt-cxx-dev               # continuous velocity search (nlopt plugin)
  libceres-dev                   # long-horizon planner (horizon plugin: L-BFGS)
  nlohmann-json3-dev             # JSON output (plugins list --json, summary.json)
  googletest libgtest-dev libgmock-dev  # tests and the conformance suites
  libbenchmark-dev               # benchmarks
  python3-matplotlib             # plots
  python3-yaml                   # the studies' registry and python/infosched_tools read YAML
  pybind11-dev python3-pybind11 python3-numpy python3-pytest  # the Python module and its tests
  libopenmpi-dev openmpi-bin     # `mpirun -n K infosched run` (optional: without it, single-process runs only)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
