#!/usr/bin/env bash
# Set everything up (first run only) and run the main job. Extra arguments go to the job.
set -euo pipefail
. "$(dirname "$0")/tools/setup_env.sh"
exec hex-evolve "$@"
