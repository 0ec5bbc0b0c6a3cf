#!/usr/bin/env bash
# Runs the fuzzers, one after the other, each for SECONDS (default 60) or for N executions:
#   tests/fuzz/run.sh [SECONDS | --runs N] [--background] [FUZZER...]
#   FUZZER: scene, sweep, mesh_obj, mesh_ply, mesh_stl, mesh_gltf, mesh_glb (default: all)
# --runs N (or --executions N) stops each fuzzer once it has run N inputs (libFuzzer's
# -runs=N) rather than after a time. --background starts every fuzzer at once, in the
# background, each writing its output to build/fuzz/logs/FUZZER.log (its last line says how
# it ended) and the fuzzer's process id to build/fuzz/logs/FUZZER.pid, and returns.
# Configures and builds the preset `fuzz` (Clang, libFuzzer, ASan + UBSan) into build/fuzz
# first. Each fuzzer keeps its corpus in build/fuzz/corpus/FUZZER, seeded from the scenes and
# meshes of the repository, and writes what it finds to build/fuzz/findings/FUZZER/. The exit
# status is 1 when any fuzzer found something (in the foreground). See docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/../.."

usage() {
    echo "usage: tests/fuzz/run.sh [SECONDS | --runs N] [--background] [FUZZER...]" >&2
    exit 2
}

seconds=60
runs=
background=false
fuzzers=()
while [ $# -gt 0 ]; do
    case "$1" in
        --runs | --executions)
            [ $# -ge 2 ] && [[ "$2" =~ ^[0-9]+$ ]] || usage
            runs=$2
            shift 2
            ;;
        --background) background=true; shift ;;
        -*) usage ;;
        *)
            # A number first is the time of each fuzzer; names follow.
            if [ ${#fuzzers[@]} -eq 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then seconds=$1; else fuzzers+=("$1"); fi
            shift
            ;;
    esac
done
[ ${#fuzzers[@]} -gt 0 ] || fuzzers=(scene sweep mesh_obj mesh_ply mesh_stl mesh_gltf mesh_glb)

[ -f build/fuzz/build.ninja ] || cmake --preset fuzz
cmake --build --preset fuzz
for fuzzer in "${fuzzers[@]}"; do
    [ -x "build/fuzz/bin/weft_fuzz_$fuzzer" ] || { echo "no fuzzer named $fuzzer" >&2; exit 2; }
done

# The seeds: the files themselves, copied (not kept twice in the repository).
seeds() {
    case "$1" in
        scene) find scenes tests/data tests/fuzz/seeds -name '*.yaml' ;;
        sweep) grep -rl --include='*.yaml' '^weft_sweep:' scenes tests ;;
        mesh_*) find tests/data tests/fuzz/seeds -name "*.${1#mesh_}" ;;
    esac
}

# Runs one fuzzer; its exit status is libFuzzer's (0: nothing found). With a second argument,
# the fuzzer runs as a child whose process id goes into that file.
run_one() {
    local fuzzer=$1
    local binary=build/fuzz/bin/weft_fuzz_$fuzzer
    local corpus=build/fuzz/corpus/$fuzzer
    local findings=build/fuzz/findings/$fuzzer
    mkdir -p "$corpus" "$findings"
    seeds "$fuzzer" | while read -r seed; do
        cp "$seed" "$corpus/seed_$(echo "$seed" | tr '/' '_')"
    done
    # A GLB's JSON chunk is glTF's JSON: one dictionary for both.
    local dictionary=tests/fuzz/${fuzzer/mesh_glb/mesh_gltf}.dict
    local options=(-timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                   -artifact_prefix="$findings/")
    if [ -n "$runs" ]; then
        options+=(-runs="$runs")
        echo "== $fuzzer: $runs executions, corpus $corpus ($(ls "$corpus" | wc -l) files)"
    else
        options+=(-max_total_time="$seconds")
        echo "== $fuzzer: $seconds s, corpus $corpus ($(ls "$corpus" | wc -l) files)"
    fi
    [ -f "$dictionary" ] && options+=(-dict="$dictionary")
    # LeakSanitizer checks every input; the suppressions are the asan suite's (leaks of
    # system libraries only, each with its reason).
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
    export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
    if [ -z "${2:-}" ]; then
        "$binary" "${options[@]}" "$corpus"
        return
    fi
    # In the background: the fuzzer's own process id in $2, so that it can be stopped.
    "$binary" "${options[@]}" "$corpus" &
    echo $! >"$2"
    wait $!
}

if $background; then
    mkdir -p build/fuzz/logs
    for fuzzer in "${fuzzers[@]}"; do
        log=build/fuzz/logs/$fuzzer.log
        pidfile=build/fuzz/logs/$fuzzer.pid
        rm -f "$pidfile"
        (
            if run_one "$fuzzer" "$pidfile"; then
                echo "== $fuzzer found nothing"
            else
                echo "== $fuzzer found something: build/fuzz/findings/$fuzzer"
            fi
        ) >"$log" 2>&1 </dev/null &
        echo "== $fuzzer: running in the background, log $log, process id in $pidfile"
    done
    exit 0
fi

status=0
for fuzzer in "${fuzzers[@]}"; do
    if ! run_one "$fuzzer"; then
        echo "== $fuzzer found something: build/fuzz/findings/$fuzzer" >&2
        status=1
    fi
done
exit $status
