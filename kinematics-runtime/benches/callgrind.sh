#!/usr/bin/env bash
# Instructions per call of each leg workload, by callgrind at two iteration
# counts (start-up cancels in the difference). Stable under machine load.
# Usage: kinematics-runtime/benches/callgrind.sh   (needs valgrind)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=$(cargo bench -p kinematics-benches --bench instructions --no-run --message-format=json 2>/dev/null \
    | sed -n 's/.*"executable":"\([^"]*instructions[^"]*\)".*/\1/p' | tail -1)
count() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$1" "$2" 2>&1 \
        | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
printf '%-24s %12s\n' workload instructions/call
for leg in ${LEGS-rpr ups ur5}; do
    extra=""
    [ "$leg" = rpr ] && extra=by_hand
    for what in fused pose_and_jacobian partials floor floor_out chain k $extra; do
        a=$(count "$leg/$what" 1000)
        b=$(count "$leg/$what" 3000)
        printf '%-24s %12d\n' "$leg/$what" $(( (b - a) / 2000 ))
    done
done
for workload in ${CLOSED_LOOP:-3rpr/legs 3rpr/fk_warm 3rpr/fk_jc_jdot 3rpr/cycle 3rpr/tracker 3rpr/step 3rpr/pose_fk 3rpr/pose_cycle 3rpr/pose_tracker stewart/legs stewart/fk_warm stewart/fk_jc_jdot stewart/cycle stewart/tracker stewart/pose_fk stewart/pose_cycle stewart/pose_tracker stewart/ik stewart/ik_actuators stewart/ik_by_hand sixrus/gn_step sixrus/fk_warm sixrus/pose_fk sixrus/pose_tracker sixrus/ik sixrus/ik_actuators sixrus/cranks_by_hand}; do
    a=$(count "$workload" 200)
    b=$(count "$workload" 600)
    printf '%-24s %12d\n' "$workload" $(( (b - a) / 400 ))
done
