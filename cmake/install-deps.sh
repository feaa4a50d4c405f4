#!/usr/bin/env bash
# Install the Debian packages PYROCRACK needs that are not installed yet.
set -euo pipefail
packages=(build-essential cmake git ccache curl ca-certificates xz-utils
          openmpi-bin libopenmpi-dev libgtest-dev
          python3 python3-numpy python3-scipy python3-matplotlib python3-pytest python3-tqdm
          python3-sphinx python3-yaml
          libyaml-dev libgmock-dev pkg-config libsuitesparse-dev clang-format)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q "${missing[@]}"
fi
