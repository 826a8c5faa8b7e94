#!/usr/bin/env bash
# Set everything up (first run only) and run the whole test suite. Extra arguments go to pytest.
set -euo pipefail
. "$(dirname "$0")/tools/setup_env.sh"
cd "$HEX_ROOT"
exec python -m pytest "$@"
