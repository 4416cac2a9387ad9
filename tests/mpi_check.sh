#!/usr/bin/env bash
# Runs the small case (and two materials, a tapping plate, a mesh hopper,
# the hopper over an outlet, open sides, a pour, a servo piston, live
# edits) over several
# processes (mpirun) and checks that every decomposition gives the bits of
# a one-process run: particles.csv,
# energy.csv, contacts.csv, the analysis CSVs and summary.json's numbers
# for 1 x 2 threads and 1, 2 (2 x 2 threads), 3 (an uneven 3 x 1 cut) and 4
# (2 x 2 columns) processes, at rest and mid-fall; that a checkpoint
# written by 2 processes resumes on 3 and one written by 3 resumes without
# mpirun to the same bits; that a job whose process dies ends with a
# message and its last checkpoint resumes to the same bits; that a process
# count the box cannot hold is refused (exit 2); that a case file one
# process cannot read ends the job with its message; and that a study
# running each case over 2 processes gives the same bits, also when
# interrupted and continued.
# Usage: mpi_check.sh FINEPACK_BIN SOURCE_DIR
set -euo pipefail
bin=$1; src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi=(mpirun --oversubscribe)
case_file="$src/examples/small.toml"
python=$(command -p -v python3)

# expect_refusal STATUS PATTERN WHAT COMMAND...: COMMAND must exit with
# STATUS and say PATTERN; WHAT names the failure otherwise.
expect_refusal() {
  local want=$1 pattern=$2 what=$3 out status
  shift 3
  set +e
  out=$("$@" 2>&1)
  status=$?
  set -e
  if [[ $status -ne $want ]] || ! grep -q -- "$pattern" <<<"$out"; then
    echo "$out"
    echo "FAIL: $what (exit $status, $want wanted)"
    exit 1
  fi
}

# same_as_reference RUN_DIR LABEL [REFERENCE_DIR]   (default: $dir/ref)
same_as_reference() {
  local f ref=${3:-$dir/ref}
  for f in particles.csv energy.csv contacts.csv rdf.csv coordination.csv walls.csv outflow.csv; do
    [[ ($f != walls.csv && $f != outflow.csv) || -f "$ref/$f" ]] || continue
    if ! cmp -s "$ref/$f" "$1/$f"; then
      echo "FAIL ($2): $f differs from the one-process run's"
      exit 1
    fi
  done
  "$python" - "$ref/summary.json" "$1/summary.json" "$2" <<'PY'
import json, sys
# What may differ: the machine's timings, memory, the process layout, and
# whether the run was resumed.
skip = {"wall_time_s", "particle_steps_per_s", "peak_memory_stepping_bytes", "threads",
        "processes", "resumed"}
a, b = (json.load(open(p)) for p in sys.argv[1:3])
diff = [k for k in a if k not in skip and a[k] != b.get(k)]
if diff:
    sys.exit(f"FAIL ({sys.argv[3]}): summary.json differs in {diff}")
PY
  echo "ok: $2"
}

"$bin" run "$case_file" --quiet --threads 1 --out "$dir/ref"
"$bin" run "$case_file" --quiet --threads 2 --out "$dir/t2"
same_as_reference "$dir/t2" "1 process x 2 threads"
for layout in "1 1" "2 1" "2 2" "3 1" "4 1"; do
  read -r np threads <<<"$layout"
  "${mpi[@]}" -np "$np" "$bin" run "$case_file" --quiet --threads "$threads" --out "$dir/p$np.$threads"
  same_as_reference "$dir/p$np.$threads" "$np processes x $threads threads"
done

# same_layouts LABEL NAME CASE_ARGS...: the case on 1 x 2 threads and on 2
# and 3 processes gives the bits of 1 x 1 (in $dir/NAME_ref).
same_layouts() {
  local label=$1 name=$2 np
  shift 2
  "$bin" run "$@" --threads 1 --out "$dir/${name}_ref"
  "$bin" run "$@" --threads 2 --out "$dir/${name}_t2"
  same_as_reference "$dir/${name}_t2" "$label, 1 process x 2 threads" "$dir/${name}_ref"
  for np in 2 3; do
    "${mpi[@]}" -np "$np" "$bin" run "$@" --threads 1 --out "$dir/${name}_p$np"
    same_as_reference "$dir/${name}_p$np" "$label, $np processes" "$dir/${name}_ref"
  done
}

# Two materials (examples/two_materials.toml: each pair of materials its
# constants, the floor of the second), as the bed forms (some 900 contacts,
# 340 on the floor).
same_layouts "two materials" two "$src/examples/two_materials.toml" --quiet \
  --set run.end_time=0.015
# A moving wall in place of the floor (examples/tap.toml: a plate that
# taps at t = 0 and 10 ms), its load in walls.csv.
tap=("$src/examples/tap.toml" --quiet --set run.end_time=0.012)
same_layouts "a tapping plate" tap "${tap[@]}"
# A mesh wall (examples/hopper.toml's cone and cylinder of 256 triangles),
# the lattice's bottom quarter falling into it: the mesh's contacts and
# their histories.
hop=("$src/examples/hopper.toml" --quiet --set run.end_time=0.02 --set "insertion.cells=[16, 16, 4]")
same_layouts "a mesh hopper" hop "${hop[@]}"
# The same hopper over an outlet in place of the floor: the spheres that
# leave from 11 ms (outflow.csv), each at the same step on every layout.
hop_out=("${hop[@]}" --set domain.floor=false --set domain.outlet_z=1e-4)
same_layouts "a hopper's outlet" hop_out "${hop_out[@]}"
if [[ $(wc -l <"$dir/hop_out_ref/outflow.csv") -lt 100 ]]; then
  echo "FAIL: fewer than 100 spheres left the hopper; the outlet's check checks little"
  exit 1
fi
# The small case open in x, its spheres shot at up to 0.1 m/s: some 190 of
# the 288 leave through its sides at x = 0 and lx (outflow.csv) while the
# rest meet no image across them.
open_x=("$case_file" --quiet --set domain.x=open --set insertion.velocity_jitter=0.1
  --set run.end_time=0.03)
same_layouts "open sides" open_x "${open_x[@]}"
if [[ $(wc -l <"$dir/open_x_ref/outflow.csv") -lt 100 ]]; then
  echo "FAIL: fewer than 100 spheres left by the open sides; the check checks little"
  exit 1
fi
# A pour (examples/pour.toml: batches of 40 spheres every millisecond
# into an empty die, 10 of them): each batch's places decided once from
# every process's spheres near the region, the spheres added where they
# fall in the columns, their tags and ids the one-process run's.
pour=("$src/examples/pour.toml" --quiet --set run.end_time=0.012 --set pour.stop=0.01)
same_layouts "a pour" pour "${pour[@]}"
# A servo piston (examples/piston.toml, started just above the falling
# lattice at 3 cm/s: it presses the bed from 4 ms, at its target from 8 ms):
# its speed from the load and stiffness summed over the processes.
sed -e 's/^point = \[0.0, 0.0, 6e-4\]/point = [0.0, 0.0, 4.9e-4]/' \
  -e 's/max_speed = 5e-3/max_speed = 3e-2/' "$src/examples/piston.toml" >"$dir/servo.toml"
grep -q '^point = \[0.0, 0.0, 4.9e-4\]' "$dir/servo.toml"
grep -q 'max_speed = 3e-2' "$dir/servo.toml"
servo=("$dir/servo.toml" --quiet --set run.end_time=0.012)
same_layouts "a servo piston" servo "${servo[@]}"
# Live edits ([[events]]): gravity off and more friction at 4 ms, gravity
# back and a wider cut-off at 8 ms (a new reach: the list rebuilt on every
# process at the same step).
cp "$case_file" "$dir/events.toml"
cat >>"$dir/events.toml" <<'TOML'

[[events]]
time = 0.004
set = { "forces.gravity" = false, "material.friction" = 0.5 }

[[events]]
time = 0.008
set = { "forces.gravity" = true, "material.vdw_cutoff" = 1e-6 }
TOML
events=("$dir/events.toml" --quiet --set run.end_time=0.012)
same_layouts "live edits" events "${events[@]}"

# Mid-fall (t = 6 ms), where some contacts slide: each pair across two
# processes' columns must count once.
"$bin" run "$case_file" --quiet --threads 1 --out "$dir/ref" --overwrite --set run.end_time=0.006
"${mpi[@]}" -np 4 "$bin" run "$case_file" --quiet --threads 1 --out "$dir/m4" \
  --set run.end_time=0.006
same_as_reference "$dir/m4" "4 processes, mid-fall"
if grep -q '"sliding_contacts": 0,' "$dir/ref/summary.json"; then
  echo "FAIL: no sliding contacts mid-fall; the check of their count checks nothing"
  exit 1
fi
"$bin" run "$case_file" --quiet --threads 1 --out "$dir/ref" --overwrite

# interrupt NP RUN_DIR [CASE ARGS...]: starts the case (the small one by
# default) on NP processes and stops it with SIGTERM once it is well under
# way (a checkpoint is written on the way out).
interrupt() {
  local np=$1 run=$2
  shift 2
  local args=("$@")
  [[ ${#args[@]} -gt 0 ]] || args=("$case_file" --quiet)
  "${mpi[@]}" -np "$np" "$bin" run "${args[@]}" --threads 1 --out "$run" &
  local pid=$!
  # Under way: some 30 rows of energy.csv (t = 3 ms of the 12 ms to rest).
  for _ in $(seq 600); do
    [[ -f "$run/energy.csv" && $(wc -l <"$run/energy.csv") -gt 30 ]] && break
    sleep 0.05
  done
  kill -TERM "$pid"
  wait "$pid" || true
  if [[ -f "$run/summary.json" || ! -f "$run/checkpoint.bin" ]]; then
    echo "FAIL: the run on $np processes was not stopped with a checkpoint"
    exit 1
  fi
}
interrupt 2 "$dir/c2"
"${mpi[@]}" -np 3 "$bin" run --resume "$dir/c2" --quiet --threads 1
same_as_reference "$dir/c2" "checkpoint of 2 processes resumed on 3"
interrupt 3 "$dir/c3"
"$bin" run --resume "$dir/c3" --quiet --threads 1
same_as_reference "$dir/c3" "checkpoint of 3 processes resumed on 1"
# resumed_on_three LABEL NAME CASE_ARGS...: the case (run by same_layouts
# as NAME) interrupted on 2 processes and resumed on 3 gives the bits of
# its one-process run.
resumed_on_three() {
  local label=$1 name=$2
  shift 2
  interrupt 2 "$dir/${name}_c2" "$@"
  "${mpi[@]}" -np 3 "$bin" run --resume "$dir/${name}_c2" --quiet --threads 1
  same_as_reference "$dir/${name}_c2" "$label's checkpoint of 2 processes resumed on 3" \
    "$dir/${name}_ref"
}
# With a tapping plate: the walls' contact histories and walls.csv.
resumed_on_three "a tapping plate" tap "${tap[@]}"
resumed_on_three "a mesh hopper" hop "${hop[@]}"
resumed_on_three "a hopper outlet" hop_out "${hop_out[@]}"
resumed_on_three "open sides" open_x "${open_x[@]}"
resumed_on_three "a pour" pour "${pour[@]}"
resumed_on_three "a servo piston" servo "${servo[@]}"
resumed_on_three "live edits" events "${events[@]}"

# A process that dies (SIGKILL to process 1, once the periodic checkpoint
# of t = 5 ms is written): the job ends with mpirun's message instead of the others
# waiting, and the last checkpoint resumes to the same bits.
run="$dir/killed"
"${mpi[@]}" -np 2 "$bin" run "$case_file" --quiet --threads 1 --out "$run" >"$dir/killed.log" 2>&1 &
pid=$!
for _ in $(seq 600); do [[ -f "$run/checkpoint.bin" ]] && break; sleep 0.05; done
victim=
for p in $(pgrep -P "$pid"); do
  tr '\0' '\n' <"/proc/$p/environ" | grep -qx OMPI_COMM_WORLD_RANK=1 && victim=$p
done
[[ -n "$victim" ]] || { echo "FAIL: process 1 of the job not found"; exit 1; }
kill -KILL "$victim"
set +e
timeout 60 tail --pid="$pid" -f /dev/null
waited=$?
wait "$pid"
status=$?
set -e
if [[ $waited -ne 0 || $status -eq 0 ]] || ! grep -q "exited on signal 9" "$dir/killed.log"; then
  cat "$dir/killed.log"
  echo "FAIL: the job did not end with a message when a process died (status $status)"
  exit 1
fi
"${mpi[@]}" -np 2 "$bin" run --resume "$run" --quiet --threads 1
same_as_reference "$run" "the last checkpoint of a job whose process died, resumed"

# 7 processes: 7 columns of 47 um, narrower than the range (60 um).
expect_refusal 2 "cannot share this box" "7 processes were not refused" \
  "${mpi[@]}" -np 7 "$bin" run "$case_file" --quiet --out "$dir/p7"
echo "ok: 7 processes refused"

# More processes x threads than cores: the run says so at its start (one
# process with too many threads, and more processes than cores).
cores=$(nproc)
over_check() {
  local what=$1 out
  shift
  out=$("$@" 2>&1) || { echo "$out"; echo "FAIL: $what did not run"; exit 1; }
  grep -q "oversubscribed" <<<"$out" || { echo "$out"; echo "FAIL: $what was not called oversubscribed"; exit 1; }
}
over_check "one process of $((cores + 1)) threads" \
  "$bin" run "$case_file" --threads $((cores + 1)) --out "$dir/over1" --set run.end_time=2e-6 --set output.progress=false
if [ $((cores + 1)) -le 6 ]; then
  over_check "$((cores + 1)) processes" \
    "${mpi[@]}" -np $((cores + 1)) "$bin" run "$case_file" --threads 1 --out "$dir/over$((cores + 1))" \
    --set run.end_time=2e-6 --set output.progress=false
fi
echo "ok: oversubscription said"

# A case file that one process cannot read: the job ends, with its message,
# instead of the others waiting for it.
set +e
out=$(timeout 120 "${mpi[@]}" -np 2 bash -c \
  '[ "$OMPI_COMM_WORLD_RANK" = 1 ] && c=/nonexistent/case.toml || c=$0; exec "$1" run "$c" --quiet --out "$2"' \
  "$case_file" "$bin" "$dir/p2unread" 2>&1)
status=$?
set -e
if [[ $status -eq 0 || $status -eq 124 ]] || ! grep -q "nonexistent/case.toml" <<<"$out"; then
  echo "$out"
  echo "FAIL: a case file one process cannot read did not end the job with its message ($status)"
  exit 1
fi
echo "ok: a case file one process cannot read ends the job"

# A study whose cases run over 2 processes each (--processes 2): the same
# bits as the cases run in the study's own process, and SIGTERM to the
# study stops the running case with a checkpoint that the next invocation
# continues.
cat >"$dir/sweep.toml" <<TOML
name = "sweep"
base = "$(realpath "$case_file")"
[sweep]
"particles.diameter" = [50e-6, 60e-6]
name = "d{particles.diameter}"
TOML
"$bin" study "$dir/sweep.toml" --quiet --threads 1 --out "$dir/study1"
"$bin" study "$dir/sweep.toml" --quiet --processes 2 --out "$dir/study2" &
pid=$!
for _ in $(seq 600); do
  f="$dir/study2/d5e-05.partial/energy.csv"
  [[ -f "$f" && $(wc -l <"$f") -gt 30 ]] && break
  sleep 0.05
done
kill -TERM "$pid"
set +e
wait "$pid"
status=$?
set -e
if [[ $status -ne 130 || ! -f "$dir/study2/d5e-05.partial/checkpoint.bin" ]]; then
  echo "FAIL: SIGTERM did not stop the study's case over processes with a checkpoint ($status)"
  exit 1
fi
"$bin" study "$dir/sweep.toml" --quiet --processes 2 --out "$dir/study2"
for c in d5e-05 d6e-05; do
  for f in particles.csv energy.csv contacts.csv; do
    if ! cmp -s "$dir/study1/$c/$f" "$dir/study2/$c/$f"; then
      echo "FAIL (study over 2 processes, interrupted and continued): $c/$f differs"
      exit 1
    fi
  done
  grep -q '"count": 2' "$dir/study2/$c/summary.json" ||
    { echo "FAIL: $c of the study did not run over 2 processes"; exit 1; }
done
grep -q '"resumed": true' "$dir/study2/d5e-05/summary.json" ||
  { echo "FAIL: the interrupted case of the study did not continue from its checkpoint"; exit 1; }
echo "ok: a study over 2 processes a case, interrupted and continued"

# --processes without a usable mpirun: refused before any case runs.
expect_refusal 2 "not on PATH" "a study over processes without mpirun was not refused" \
  env PATH=/nonexistent "$bin" study "$dir/sweep.toml" --quiet --processes 2 --out "$dir/s3"
if [[ $(id -u) -eq 0 ]]; then
  expect_refusal 2 "OMPI_ALLOW_RUN_AS_ROOT=1" \
    "a study over processes as root without OpenMPI's permissions was not refused" \
    env -u OMPI_ALLOW_RUN_AS_ROOT "$bin" study "$dir/sweep.toml" --quiet --processes 2 \
    --out "$dir/s4"
fi
echo "ok: a study over processes without a usable mpirun is refused"
