# Sourced by the campaign tests (with $src and $work set): an empty folder $work and a
# one-node Slurm in $work/cluster (SLURM_CONF exported), stopped when the test's shell exits.
rm -rf "$work"
mkdir -p "$work"
trap '"$src/scripts/slurm-one-node.sh" stop "$work/cluster"' EXIT
eval "$("$src/scripts/slurm-one-node.sh" start "$work/cluster")"
