#!/usr/bin/env bash
# Installs the Debian 12 packages coopdyn needs, and only those that are missing.
set -euo pipefail
packages=(build-essential cmake ninja-build git libeigen3-dev libsundials-dev catch2 libbenchmark-dev
          libcli11-dev python3-matplotlib)
missing=()
for pkg in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y "${missing[@]}"
fi
