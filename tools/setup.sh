#!/usr/bin/env bash
# Installs what fdem needs on Debian 12 (as root), only the packages still missing.
set -euo pipefail
pkgs=(build-essential cmake ccache libdeal.ii-dev libeigen3-dev gmsh numdiff perl
      python3 python3-matplotlib python3-vtk9)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fdem setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
