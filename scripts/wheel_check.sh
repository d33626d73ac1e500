#!/usr/bin/env bash
# The wheel on its own: `python -m build` makes an sdist and a wheel, and the wheel is
# installed into a fresh virtual environment outside the repository, where hapf --version,
# hapf reproduce, hapf simulate and hapf serve must work. Any failure fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=${VENV:-.venv}
DIST=build/dist
rm -rf "$DIST"
# Built from the source tree (both flags), with the venv's build tools (no isolation):
# the wheel reuses the build directory that `pip install .` keeps.
"$VENV/bin/python" -m build --sdist --wheel --no-isolation --outdir "$DIST" . >/dev/null
wheel=$(ls "$DIST"/hapf-*.whl)
sdist=$(ls "$DIST"/hapf-*.tar.gz)
echo "wheel_check: built $(basename "$wheel") and $(basename "$sdist")"

work=$(mktemp -d /tmp/hapf-wheel-XXXXXX)
server=""
cleanup() { [ -n "$server" ] && kill "$server" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
python3 -m venv "$work/venv"
"$work/venv/bin/python" -m pip install -q "$(realpath "$wheel")[plot,web]"
cd "$work"  # nothing of the repository is reachable from here
bin="$work/venv/bin"

# 1. The version printed is the package metadata's.
meta=$("$bin/python" -c "import importlib.metadata as m; print(m.version('hapf'))")
printed=$("$bin/hapf" --version)
[ "$printed" = "hapf $meta" ] || { echo "wheel_check: --version printed '$printed', metadata $meta"; exit 1; }

# 2. The paper's figures.
"$bin/hapf" reproduce --out "$work/paper" >/dev/null
for n in 1 2 3 4 5 6 7 8; do
  ls "$work/paper"/fig${n}_*.png >/dev/null || { echo "wheel_check: no Fig. $n"; exit 1; }
done
[ -s "$work/paper/results.md" ] || { echo "wheel_check: no results.md"; exit 1; }

# 3. A shipped scenario, by name (the package carries them).
"$bin/hapf" simulate tb3_house_walkers --no-animation --out "$work/episode" >/dev/null
[ -s "$work/episode/summary.json" ] || { echo "wheel_check: no episode summary"; exit 1; }

# 4. The package data: the map files, the page's files, the type stub and marker.
"$bin/python" - <<'PY'
from pathlib import Path
import hapf, hapf_cpp
from hapf.maps.catalogue import SHIPPED_MAPS
package = Path(hapf.__file__).parent
for need in (SHIPPED_MAPS / "narrow.yaml", SHIPPED_MAPS / "narrow.pgm", SHIPPED_MAPS / "map2.scen",
             package / "web" / "static" / "index.html", package / "py.typed",
             Path(hapf_cpp.__file__).with_name("hapf_cpp.pyi")):
    assert need.is_file(), f"wheel_check: {need} is not in the wheel"
PY
"$bin/hapf" plan "$("$bin/python" -c 'from hapf.maps.catalogue import SHIPPED_MAPS; print(SHIPPED_MAPS / "narrow.yaml")')" >/dev/null

# 5. The playground's page and the JSON API, over HTTP.
port=$("$bin/python" -c "import socket; s=socket.socket(); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])")
"$bin/hapf" serve --port "$port" >"$work/serve.log" 2>&1 &
server=$!
"$bin/python" - "$port" <<'PY'
import json, sys, time, urllib.request
base = f"http://127.0.0.1:{sys.argv[1]}"
for _ in range(100):
    try:
        page = urllib.request.urlopen(base + "/", timeout=2).read().decode()
        break
    except OSError:
        time.sleep(0.1)
else:
    sys.exit("wheel_check: hapf serve did not answer")
assert "<html" in page.lower() and "hapf" in page.lower(), page[:200]
maps = json.loads(urllib.request.urlopen(base + "/api/maps", timeout=5).read())
assert maps, "wheel_check: the API lists no maps"
PY
echo "wheel_check: version, reproduce, simulate and serve pass in a fresh venv"
