#!/usr/bin/env bash
# Installs the Debian 12 packages the build, tests, demo and benchmarks need.
# Idempotent: packages already present are not downloaded again.
set -euo pipefail
PACKAGES=(
  build-essential cmake ccache pkg-config
  libopencv-dev libopencv-contrib-dev opencv-doc
  libeigen3-dev libceres-dev libopengv-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev clang-format
  pybind11-dev python3-dev python3-numpy python3-pytest python3-opencv
  libpcl-dev
  # ROS 1 (Debian 12's packages) for the nodes of apps/ros (-DWITH_ROS=ON): the C++ client, the messages,
  # tf2, the master for the tests and roslaunch for the launch files
  catkin libroscpp-dev libstd-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev libnav-msgs-dev libtf2-ros-dev
  libvisualization-msgs-dev
  python3-rosmaster python3-roslaunch
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install_deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install_deps: done"
