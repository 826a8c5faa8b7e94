# Source me: creates .venv in the checkout with everything installed, and activates it.
# Re-running is fast: the install is skipped while requirements.txt and the setup.py files are unchanged.
set -e
HEX_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HEX_VENV="${HEX_VENV:-$HEX_ROOT/.venv}"
PYTHON="${PYTHON:-python3}"
if [ ! -x "$HEX_VENV/bin/python" ]; then
  echo "setup: creating $HEX_VENV"
  "$PYTHON" -m venv "$HEX_VENV"
fi
stamp="$HEX_VENV/.hex-installed"
want="$(cat "$HEX_ROOT/requirements.txt" "$HEX_ROOT"/src/hex_*/setup.py | sha256sum | cut -d' ' -f1)"
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "setup: installing requirements and the hex_* packages into $HEX_VENV"
  "$HEX_VENV/bin/python" -m pip install -q --disable-pip-version-check --upgrade pip
  "$HEX_VENV/bin/python" -m pip install -q --disable-pip-version-check -r "$HEX_ROOT/requirements.txt"
  for pkg in "$HEX_ROOT"/src/hex_*/; do
    "$HEX_VENV/bin/python" -m pip install -q --disable-pip-version-check --no-deps -e "$pkg"
  done
  echo "$want" > "$stamp"
fi
# shellcheck disable=SC1091
. "$HEX_VENV/bin/activate"
# Isolate from any other ROS 2 graph on this machine or network unless the user asks otherwise
# (for ros2 CLI tools; the project's own entry points bind DDS to loopback: hex_common.network).
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
set +e
