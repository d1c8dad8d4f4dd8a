#!/usr/bin/env bash
# A signal stops an evolution run under mpirun as it stops one process: rank 0 gives up the
# generation under way, saves a checkpoint of the last finished one, every rank exits with
# 128 + the signal, no process is left, and --resume ends as the uninterrupted run does.
#   TARGET ranks:  the signal goes to every rank (what SLURM does on a requeue or scancel);
#                  mpirun exits with the ranks' code.
#   TARGET mpirun: the signal goes to mpirun, which sends SIGTERM to every rank (for SIGINT too)
#                  and exits 1 whatever they return.
# mpirun, signalled or once a rank exits with a nonzero code, sends the ranks still there SIGTERM
# odls_base_sigkill_timeout seconds later (1 by default) and SIGKILL as long again after: 10 here,
# so that the verdict never depends on how fast the ranks end.
# usage: check_mpi_stop.sh ANIMAT MPIRUN WORK INT|TERM ranks|mpirun
set -euo pipefail
animat=$1 mpirun_exe=$2 work=$3 sig=$4 target=$5
rm -rf "$work"
mkdir -p "$work/ranks"
cd "$work"

fail() {
  echo "FAIL ($sig to $target): $*"
  for f in err.txt resume.err; do [ -f $f ] && { echo "--- $f"; cat $f; }; done
  exit 1
}

children() {  # children PID NAME: the processes named NAME whose parent is PID (from /proc)
  local s line name fields
  for s in /proc/[0-9]*/stat; do
    { read -r line <"$s"; } 2>/dev/null || continue  # PID (NAME) STATE PARENT ...
    name=${line#*(}
    name=${name%)*}
    read -r -a fields <<<"${line##*) }"
    [ "${fields[1]}" = "$1" ] || continue
    [ "$2" = "*" ] || [ "$name" = "$2" ] || continue
    s=${s#/proc/}
    echo "${s%/stat}"
  done
}

mpirun=("$mpirun_exe" --oversubscribe --allow-run-as-root --mca odls_base_sigkill_timeout 10)
signum=$(kill -l "$sig")
if [ "$target" = ranks ]; then rank_sig=$sig; else rank_sig=TERM; fi
rank_code=$((128 + $(kill -l "$rank_sig")))

# Runs until it is stopped; a generation takes a few milliseconds.
cat >endless.yaml <<'EOF'
format: animat-experiment
version: 1
name: endless
development: {steps: 200, max_cells: 12}
tests: {locomotion_steps: 200, settle_steps: 20, food_steps: 200}
fitness: {t_max: 200}
ga: {population: 6, elitism: 1, tournament: 2, max_generations: 100000000,
     plateau_generations: 100000000}
output: {checkpoint_every: 3}
EOF
# Each rank's own exit code. The wrapper itself ignores the signals (animat sets its handlers).
cat >rank.sh <<'EOF'
trap '' INT TERM
"$@" && rc=0 || rc=$?
echo "$rc" >"ranks/rank_$OMPI_COMM_WORLD_RANK"
exit "$rc"
EOF

"${mpirun[@]}" -n 2 bash rank.sh "$animat" evolve endless.yaml --threads 1 --out run \
  >out.txt 2>err.txt &
mp=$!
# Until generation 1 is in generations.csv (the header, 0 and 1).
for ((i = 0; ; i++)); do
  [ -f run/generations.csv ] && [ "$(wc -l <run/generations.csv)" -ge 3 ] && break
  kill -0 $mp 2>/dev/null || fail "mpirun ended before generation 1"
  if ((i > 3000)); then
    kill -KILL $mp
    fail "no generation 1 after 300 s"
  fi
  sleep 0.1
done
ranks=()
for w in $(children $mp '*'); do mapfile -t -O ${#ranks[@]} ranks < <(children "$w" animat); done
[ ${#ranks[@]} -eq 2 ] || fail "expected 2 animat ranks under mpirun, found ${#ranks[@]}"

if [ "$target" = ranks ]; then kill -s "$sig" "${ranks[@]}"; else kill -s "$sig" $mp; fi
wait $mp && rc=0 || rc=$?

if [ "$target" = ranks ]; then
  [ "$rc" -eq $((128 + signum)) ] || fail "mpirun exit code $rc, not $((128 + signum))"
else
  [ "$rc" -ne 0 ] || fail "mpirun exit code 0 after a signal"
fi
for r in 0 1; do
  [ -f ranks/rank_$r ] || fail "rank $r left no exit code"
  [ "$(cat ranks/rank_$r)" -eq $rank_code ] ||
    fail "rank $r exit code $(cat ranks/rank_$r), not $rank_code"
done
for ((i = 0; ; i++)); do  # mpirun has waited for them; a moment for the last to be reaped
  left=0
  for p in "${ranks[@]}"; do kill -0 "$p" 2>/dev/null && left=1; done
  [ $left -eq 0 ] && break
  ((i < 300)) || fail "animat processes left: ${ranks[*]}"
  sleep 0.1
done

g=$(sed -n "s/.*interrupted by SIG$rank_sig after generation \([0-9]*\).*/\1/p" run/evolve.log)
[ -n "$g" ] || fail "no 'interrupted by SIG$rank_sig after generation N' in evolve.log"
# A signalled mpirun may no longer pass on what the ranks print; otherwise rank 0 says it.
if [ "$target" = ranks ]; then
  grep -q "interrupted by SIG$rank_sig after generation $g; .*evolve --resume run" err.txt ||
    fail "rank 0 did not say what was saved and how to resume"
fi
checkpoint=run/$(printf 'checkpoint_%06d.yaml' "$g")
[ -f "$checkpoint" ] || fail "$checkpoint not written"
last=$(tail -n 1 run/generations.csv)
[ "${last%%,*}" = "$g" ] || fail "generation $g is not the last finished one: $last"

# The run goes on from its checkpoint to where an uninterrupted one of one process is.
to=$((g + 2))
"${mpirun[@]}" -n 2 "$animat" evolve --resume run --generations $to --threads 1 \
  >resume.out 2>resume.err || fail "--resume under mpirun failed"
"$animat" evolve endless.yaml --generations $to --threads 1 --out ref >ref.out 2>&1 ||
  fail "the uninterrupted run failed"
untimed() { cut -d, -f1-11 "$1/generations.csv"; }
[ "$(untimed run)" = "$(untimed ref)" ] || fail "generations.csv is not the uninterrupted run's"
# The champion without the lines naming the session that wrote it (start time, threads, ranks).
unsessioned() { grep -v -E '^  (started|threads|ranks): ' "$1/champion.yaml"; }
[ "$(unsessioned run)" = "$(unsessioned ref)" ] ||
  fail "champion.yaml is not the uninterrupted run's"
echo "SIG$sig to $target: stopped after generation $g, every rank exit $rank_code, mpirun $rc," \
  "resumed to $to as the uninterrupted run"
