#!/usr/bin/env bash
# The paper's planning experiment on a fresh Debian 12 machine: installs the dependencies, builds
# lightnav and drives the paper room to all four targets with the CLF-CBF-QP-SRP planner, then prints
# the summary table. Outputs land in runs/paper_room-<target>-cbf/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh build -DLIGHTNAV_BUILD_TESTS=OFF -DLIGHTNAV_BUILD_BENCH=OFF
./build/apps/lightnav/lightnav run scenarios/paper_room.ini --target all --planner cbf \
  --localization truth --local-planner none --out runs
