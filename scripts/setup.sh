#!/usr/bin/env bash
# Installs every Debian package the build, the tests and the plots need. Idempotent; quiet when all is there.
set -euo pipefail
packages=(g++ cmake make git libgtest-dev libbenchmark-dev libeigen3-dev libhdf5-dev libtomlplusplus-dev
          libcli11-dev libfmt-dev python3-numpy python3-matplotlib python3-h5py python3-scipy
          slurm-wlm munge)  # slurm-wlm, munge: the test of the study on Slurm (tests/slurm/)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" > /dev/null
