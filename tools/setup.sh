#!/usr/bin/env bash
# Installs what the project needs and is missing: Debian packages (as root or with sudo) and a
# Python venv in .venv with the tools of tools/requirements.txt. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

apt_packages=()
command -v cc >/dev/null 2>&1 || apt_packages+=(build-essential)
command -v python3 >/dev/null 2>&1 || apt_packages+=(python3)
python3 -c "import venv, ensurepip" >/dev/null 2>&1 || apt_packages+=(python3-venv)
[ -f /usr/include/simbody/Simbody.h ] || apt_packages+=(libsimbody-dev)
[ -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ] || apt_packages+=(fonts-dejavu-core)
if ((${#apt_packages[@]})); then
    echo "setup: installing Debian packages: ${apt_packages[*]}"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${apt_packages[@]}"
fi

if ! .venv/bin/python -c "import fmpy, pytest, matplotlib, numpy, libcosimpy, fmu_manipulation_toolbox, ray, pyarrow" >/dev/null 2>&1; then
    echo "setup: creating .venv with $(grep -v '^#' tools/requirements.txt | tr '\n' ' ')"
    python3 -m venv .venv
    .venv/bin/pip install -q --disable-pip-version-check -r tools/requirements.txt
fi
echo "setup: ready"
