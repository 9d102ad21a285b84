#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages kestrel needs. Idempotent: silent and quick when everything is
# present; a clear message when something is missing and we are not root.
#   tools/deps.sh host    compilers, CppUTest, Eigen, OpenCV, Python plotting and training (PyTorch)
#   tools/deps.sh cross   the Raspberry Pi cross toolchains, qemu-user, CppUTest for armhf/arm64
set -euo pipefail
what=${1:-host}

host_pkgs=(g++ make cpputest libcpputest-dev libeigen3-dev python3 python3-matplotlib
           clang libclang-rt-14-dev file binutils libopencv-dev libyaml-cpp-dev
           python3-numpy python3-pil python3-tqdm python3-torch python3-torchvision)
cross_pkgs=(crossbuild-essential-armhf crossbuild-essential-arm64 qemu-user
            libcpputest-dev:armhf libcpputest-dev:arm64)
foreign_archs=()

case "$what" in
  host) pkgs=("${host_pkgs[@]}") ;;
  cross) pkgs=("${cross_pkgs[@]}"); foreign_archs=(armhf arm64) ;;
  *) echo "deps: unknown set '$what' (host or cross)" >&2; exit 2 ;;
esac

missing=()
native=$(dpkg --print-architecture)
installed() {  # a plain name means the native (or arch-all) package; name:arch means that arch
  local name=${1%%:*} want=${1#*:}
  [[ $1 == *:* ]] || want=$native
  dpkg-query -W -f='${Status} ${Architecture}\n' "$name" 2>/dev/null |
    grep -qE "^install ok installed ($want|all)$"
}
for p in "${pkgs[@]}"; do
  installed "$p" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

if [[ $(id -u) -ne 0 ]]; then
  echo "deps: missing Debian packages: ${missing[*]}" >&2
  echo "deps: run this as root (make deps / make deps-cross), or install them yourself" >&2
  exit 1
fi

echo "deps: installing ${missing[*]}"
for a in "${foreign_archs[@]}"; do
  dpkg --print-foreign-architectures | grep -qx "$a" || dpkg --add-architecture "$a"
done
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "deps: done"
