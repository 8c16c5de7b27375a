#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz and runs each for a given
# time; prints executions per second, the corpus size and any crash, timeout, OOM or slow
# input found. Usage (from anywhere in the source tree):
#
#   tests/fuzz/run.sh TARGET|all SECONDS
#
# TARGET: scenario_loader, pcf_decoder or pcap_reader. Environment: JOBS (build jobs,
# default 1), BUILD_DIR (default <source>/build-fuzz), FUZZ_ARGS (extra libFuzzer options),
# TTESIM (an uninstrumented ttesim, default <source>/build/ttesim, to time slow inputs).
# Exit status 1 if a target found something; its inputs are in BUILD_DIR/fuzz/artifacts/TARGET/
# <date-time of the run>.
# Findings: crashes, sanitizer reports, check failures (tests/fuzz/*_entry.h), more than 2 GB,
# and inputs slower than 1 s. The instrumented code is about 10x slower than a release build,
# so libFuzzer aborts only after 10 s; an input it reports as slow (over 1 s instrumented) is
# timed again with TTESIM (`check` or `delays`) and is a finding if it takes over 1 s there.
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
    artifacts=$build/fuzz/artifacts/$t/$(date +%Y%m%d-%H%M%S)
    log=$build/fuzz/$t.log
    mkdir -p "$work" "$artifacts"
    regressions=()
    [[ -d $src/tests/fuzz/regressions/$t ]] && regressions=("$src/tests/fuzz/regressions/$t")
    echo "== $t: ${seconds} s"
    # -timeout: 10 s instrumented is a hang; -rss_limit_mb: more than 2 GB is out of memory;
    # -report_slow_units: inputs over 1 s are saved as slow-unit-* files (timed below).
    # shellcheck disable=SC2046
    "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -report_slow_units=1 \
        -print_final_stats=1 -artifact_prefix="$artifacts/" $(options_for "$t") ${FUZZ_ARGS:-} \
        "$work" "$src/tests/fuzz/corpus/$t" "${regressions[@]}" > "$log" 2>&1 || true
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
    files=$(find "$work" -type f | wc -l)
    bytes=$(du -sb "$work" | cut -f1)
    echo "   ${runs:-?} executions, ${rate:-?} exec/s, peak RSS ${rss:-?} MB; corpus $files files, $bytes bytes (log: $log)"
    # Slow inputs: a finding only if the release build is slow too.
    release=${TTESIM:-$src/build/ttesim}
    while IFS= read -r slow; do
        [[ -n $slow ]] || continue
        case $t in
        scenario_loader) cmd=(check "$slow") ;;
        pcap_reader) cmd=(delays "$slow") ;;
        *) cmd=() ;;
        esac
        if [[ -x $release && ${#cmd[@]} -gt 0 ]]; then
            start=$(date +%s%N)
            "$release" "${cmd[@]}" > /dev/null 2>&1 || true
            ms=$((($(date +%s%N) - start) / 1000000))
            echo "   slow input $(basename "$slow"): ${ms} ms with $release ${cmd[0]}"
            ((ms <= 1000)) && mv "$slow" "$artifacts/checked-$(basename "$slow")"
        fi
    done < <(find "$artifacts" -name 'slow-unit-*')
    found=$(find "$artifacts" -type f ! -name 'checked-*' | sort)
    if [[ -n $found ]] || grep -q "^==[0-9]*==ERROR\|^SUMMARY: libFuzzer" "$log"; then
        echo "   FOUND (inputs in $artifacts):"
        echo "$found" | sed 's/^/     /'
        grep -m3 "ttesim fuzz check failed\|^SUMMARY\|runtime error" "$log" | sed 's/^/     /' || true
        status=1
    else
        echo "   nothing found"
    fi
done
exit $status
