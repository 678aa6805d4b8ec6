#!/bin/sh
# Installs the PyTorch peer's dependencies from Debian: python3-torch, and OpenBLAS so that
# torch's libblas.so.3 is not the (10x slower) reference BLAS (docs/performance.md).
# Kept out of tools/bootstrap.sh: only the learner benchmark needs it.
set -eu
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends python3-torch libopenblas0-pthread
echo "libblas.so.3 -> $(readlink -f /usr/lib/x86_64-linux-gnu/libblas.so.3)"
