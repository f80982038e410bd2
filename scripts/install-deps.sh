#!/usr/bin/env bash
# Installs every build, test and benchmark dependency of mamp from Debian 12's packages.
# Idempotent: apt-get skips what is already installed. Run as root or with sudo available.
set -euo pipefail

packages=(
  build-essential cmake clang-format
  libompl-dev ompl-demos
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libboost-program-options-dev
  libboost-dev
  libeigen3-dev libfcl-dev libccd-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libcairo2-dev libassimp-dev libcpp-httplib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib python3-yaml
  libgif-dev
  # the viewer's browser tests (tests/browser/) and the server's load test
  chromium chromium-driver python3-selenium python3-pil
  # the sanitizer run and the fuzzers (scripts/sanitize-tests.sh, scripts/fuzz.sh)
  clang libclang-rt-14-dev
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${packages[@]}"
