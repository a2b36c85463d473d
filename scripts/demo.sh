#!/usr/bin/env bash
# Installs what is missing, builds, and opens the right cabinet door in real physics.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/replan motion --scene cabinet --seed 1 \
  --program 'reset_reward()
minimize_l2_distance_reward("palm", "wooden_cabinet_right_handle")
set_joint_fraction_reward("wooden_cabinet_right_door", 1, primary_reward=True)
execute_plan()' "$@"
