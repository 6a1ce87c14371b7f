#!/usr/bin/env bash
# Opens a run's snapshots in ParaView (pvpython, no window) and prints what it read:
# scripts/paraview-check.sh RUN_DIR. Exits 77 when pvpython is not installed (Debian:
# apt-get install paraview python3-paraview), 1 when ParaView cannot read the files.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 RUN_DIR" >&2; exit 2; }
if ! command -v pvpython >/dev/null; then
  echo "paraview check: no pvpython (apt-get install paraview python3-paraview)" >&2
  exit 77
fi
exec pvpython --force-offscreen-rendering "$(dirname "$0")/paraview-check.py" "$1"
