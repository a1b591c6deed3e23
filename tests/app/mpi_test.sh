#!/usr/bin/env bash
# Issue 9: a 2-rank MPI run equals the threaded run (evolve, evaluate, tournament), and a run
# whose worker rank dies leaves its checkpoint intact and resumes without MPI to the same end.
set -euo pipefail
walklab=$1
assets=$2
tmp=$(mktemp -d)
trap 'cat "$tmp/killed.err" > "${MPI_TEST_LOG:-/dev/null}" 2>/dev/null; rm -rf "$tmp"' EXIT
mpi="mpirun --oversubscribe --allow-run-as-root -np 2"
export OMPI_MCA_rmaps_base_oversubscribe=1
fail() { echo "FAIL: $*" >&2; exit 1; }
no_wall() { cut -d, -f1-8,10- "$1"; }  # log.csv without the wall_seconds column

# evolve
$mpi "$walklab" evolve -p 12 -g 4 --seed 8 --budget 500 --out "$tmp/mpi" --mpi -j 1 -q
"$walklab" evolve -p 12 -g 4 --seed 8 --budget 500 --out "$tmp/threads" -j 2 -q
diff <(no_wall "$tmp/mpi/log.csv") <(no_wall "$tmp/threads/log.csv") || fail "evolve: MPI log differs from the threaded log"
diff <(grep -v '"command"' "$tmp/mpi/best.json") <(grep -v '"command"' "$tmp/threads/best.json") || fail "evolve: best.json differs"

# evaluate
controller="$assets/controllers/lpd-bootstrap.json"
a=$($mpi "$walklab" evaluate -c "$controller" -n 9 --seed 3 --json -q --mpi)
b=$("$walklab" evaluate -c "$controller" -n 9 --seed 3 --json -q)
[ "$a" = "$b" ] || fail "evaluate: MPI JSON differs: $a vs $b"

# the 3D walker: evaluate and a tiny evolution, the model sent along with each batch
controller3d="$assets/controllers/3d-bootstrap.json"
a=$($mpi "$walklab" evaluate -c "$controller3d" -n 4 --seed 3 --budget 100 --json -q --mpi -j 1)
b=$("$walklab" evaluate -c "$controller3d" -n 4 --seed 3 --budget 100 --json -q -j 2)
[ "$a" = "$b" ] || fail "evaluate 3D: MPI JSON differs: $a vs $b"
$mpi "$walklab" evolve --model 3d --topology SIL --from "$controller3d" -p 4 -g 2 --seed 5 --budget 100 --out "$tmp/mpi3d" --mpi -j 1 -q
"$walklab" evolve --model 3d --topology SIL --from "$controller3d" -p 4 -g 2 --seed 5 --budget 100 --out "$tmp/threads3d" -j 2 -q
diff <(no_wall "$tmp/mpi3d/log.csv") <(no_wall "$tmp/threads3d/log.csv") || fail "evolve 3D: MPI log differs from the threaded log"

# tournament
a=$($mpi "$walklab" tournament --run "$tmp/mpi" --candidate-trials 2 --trials 5 --json -q --mpi -o "$tmp/w1.json")
b=$("$walklab" tournament --run "$tmp/threads" --candidate-trials 2 --trials 5 --json -q -o "$tmp/w2.json")
strip() { sed -e 's/"run":"[^"]*",//' -e 's/,"controller":"[^"]*"//'; }
[ "$(echo "$a" | strip)" = "$(echo "$b" | strip)" ] || fail "tournament: MPI JSON differs: $a vs $b"

# A worker rank dies mid-run: the run stops, its checkpoint stays valid, and it resumes without MPI.
$mpi "$walklab" evolve -p 12 -g 40 --seed 8 --budget 500 --out "$tmp/killed" --mpi -j 1 -q 2> "$tmp/killed.err" &
runner=$!
for _ in $(seq 1 3000); do
  rows=$(($( (cat "$tmp/killed/log.csv" 2>/dev/null || true) | wc -l) - 1))
  [ "$rows" -ge 2 ] && break
  sleep 0.01
done
worker=""
for pid in $(pgrep -f "killed --mpi" || true); do
  if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then worker=$pid; fi
done
[ -n "$worker" ] || fail "could not find the worker rank (the run may have ended too soon)"
kill -9 "$worker"
if wait "$runner"; then fail "the run went on after its worker rank died"; fi
"$walklab" evolve --resume "$tmp/killed" -q
"$walklab" evolve -p 12 -g 40 --seed 8 --budget 500 --out "$tmp/whole" -j 2 -q
diff <(no_wall "$tmp/killed/log.csv") <(no_wall "$tmp/whole/log.csv") || fail "resumed run differs from an uninterrupted one"
echo "mpi: evolve, evaluate (2D and 3D) and tournament equal the threaded runs; a dead rank's run resumed exactly"
