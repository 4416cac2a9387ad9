# Sourced by the benchmark scripts that time the peers' settled bed, with
# `here` the repository's root. Sets `peers` (PEERS_DIR, default
# ../shared/peers beside the repository), `built` (finepack_binary.sh),
# `work` (a temporary folder, removed on exit), `py` (Debian's python3,
# which has numpy) and OpenMPI's permission to run as root (mpirun refuses
# otherwise). `settled_bed CSV` writes the peers' settled 50 um bed
# (mono50_settled.data, 4500 spheres) as a finepack particle list and
# prints its box, "lx ly" in m.
peers=${PEERS_DIR:-"$here/../shared/peers"}
source "$here/bench/finepack_binary.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
py=/usr/bin/python3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
settled_bed() { "$py" "$here/bench/lammps_data_to_csv.py" "$peers/mono50_settled.data" "$1"; }
