#!/usr/bin/env bash
# System libraries for headless MuJoCo rendering (MUJOCO_GL=osmesa) and video export; used by `make setup`.
# Installs with apt when run as root (CI, containers); otherwise prints what to install.
set -euo pipefail
pkgs=(libosmesa6 libgl1 libegl1)
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "install_system_deps: no apt-get; install OSMesa/EGL for headless MuJoCo yourself: ${missing[*]}" >&2
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install_system_deps: run as root or: sudo apt-get install -y ${missing[*]}" >&2
  exit 0
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
