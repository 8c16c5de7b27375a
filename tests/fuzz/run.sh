#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz and runs each for a given
# time; prints executions per second, the corpus size and any crash, timeout, OOM or slow
# input found. Usage (from anywhere in the source tree):
#
#   tests/fuzz/run.sh TARGET|all SECONDS
#
# TARGET: scenario_loader, pcf_decoder or pcap_reader. Environment: JOBS (build jobs,
# default 1), BUILD_DIR (default <source>/build-fuzz), FUZZ_ARGS (extra libFuzzer options).
# Exit status 1 if a target found something; its inputs are in BUILD_DIR/fuzz/artifacts/TARGET.
# The seed corpus (tests/fuzz/corpus) and the regressions (tests/fuzz/regressions) are read,
# never written: new inputs go to BUILD_DIR/fuzz/corpus/TARGET, kept between runs.
set -euo pipefail

usage() {
    echo "usage: $0 scenario_loader|pcf_decoder|pcap_reader|all SECONDS" >&2
    exit 2
}
[[ $# -eq 2 ]] || usage
targets=("$1")
[[ $1 == all ]] && targets=(scenario_loader pcf_decoder pcap_reader)
seconds=$2
[[ $seconds =~ ^[0-9]+$ ]] || usage
for t in "${targets[@]}"; do
    case $t in scenario_loader | pcf_decoder | pcap_reader) ;; *) usage ;; esac
done

src=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD_DIR:-$src/build-fuzz}
jobs=${JOBS:-1}

if [[ ! -f $build/CMakeCache.txt ]]; then
    launcher=()
    command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    cmake -S "$src" -B "$build" -DTTESIM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" > /dev/null
fi
cmake --build "$build" -j "$jobs" --target "${targets[@]/#/fuzz_}" > "$build/fuzz-build.log" 2>&1 ||
    { tail -30 "$build/fuzz-build.log"; echo "build failed (log: $build/fuzz-build.log)" >&2; exit 2; }

# Per target: the longest input worth trying and the extra options.
#  - scenario_loader: real scenarios are up to 8 KB; a dictionary of the loader's keys.
#  - pcf_decoder: one frame, at most 1518 B (a little more to cross the limit).
#  - pcap_reader: a capture of a few dozen records.
options_for() {
    case $1 in
    scenario_loader) echo "-max_len=16384 -dict=$src/tests/fuzz/scenario_loader.dict" ;;
    pcf_decoder) echo "-max_len=1600" ;;
    pcap_reader) echo "-max_len=16384" ;;
    esac
}

status=0
for t in "${targets[@]}"; do
    work=$build/fuzz/corpus/$t
    artifacts=$build/fuzz/artifacts/$t
    log=$build/fuzz/$t.log
    mkdir -p "$work" "$artifacts"
    regressions=()
    [[ -d $src/tests/fuzz/regressions/$t ]] && regressions=("$src/tests/fuzz/regressions/$t")
    before=$(find "$artifacts" -type f | wc -l)
    echo "== $t: ${seconds} s"
    # -timeout: an input taking longer than 2 s is a hang (the limit for a finding is 1 s of
    #   the uninstrumented code; ASan/UBSan and a shared machine slow it down about 2x);
    # -rss_limit_mb: more than 2 GB is an out-of-memory finding;
    # -report_slow_units: inputs over 1 s are saved as slow-unit-* files.
    # shellcheck disable=SC2046
    "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=2 -rss_limit_mb=2048 -report_slow_units=1 \
        -print_final_stats=1 -artifact_prefix="$artifacts/" $(options_for "$t") ${FUZZ_ARGS:-} \
        "$work" "$src/tests/fuzz/corpus/$t" "${regressions[@]}" > "$log" 2>&1 || true
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
    files=$(find "$work" -type f | wc -l)
    bytes=$(du -sb "$work" | cut -f1)
    echo "   ${runs:-?} executions, ${rate:-?} exec/s, peak RSS ${rss:-?} MB; corpus $files files, $bytes bytes (log: $log)"
    found=$(find "$artifacts" -type f | sort)
    if [[ $(echo -n "$found" | grep -c .) -gt $before ]] || grep -q "^==[0-9]*==ERROR\|^SUMMARY: libFuzzer" "$log"; then
        echo "   FOUND (inputs in $artifacts):"
        echo "$found" | sed 's/^/     /'
        grep -m3 "ttesim fuzz check failed\|^SUMMARY\|runtime error" "$log" | sed 's/^/     /' || true
        status=1
    else
        echo "   nothing found"
    fi
done
exit $status
