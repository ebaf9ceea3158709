#!/usr/bin/env bash
# Installs the npm test tools of tests/tools/gltf-validator (the Khronos glTF-Validator and
# glTF-Transform) at the versions of its package-lock.json. Idempotent; needs node and npm
# (Debian 12: nodejs, npm), installed here when missing.
set -euo pipefail
cd "$(dirname "$0")/../tests/tools/gltf-validator"

if ! command -v npm >/dev/null; then
  if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get install -y -q --no-install-recommends nodejs npm
fi

if [ -f node_modules/.package-lock.json ] && cmp -s package-lock.json node_modules/.package-lock.json 2>/dev/null; then
  echo "install-test-tools: already installed"
  exit 0
fi
npm ci --no-audit --no-fund
echo "install-test-tools: done"
