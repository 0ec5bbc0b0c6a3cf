#!/usr/bin/env bash
# Runs the fuzzers for SECONDS each (default 60), one after the other:
#   tests/fuzz/run.sh SECONDS [FUZZER...]      FUZZER: scene, mesh_obj, mesh_ply, mesh_stl
# Configures and builds the preset `fuzz` (Clang, libFuzzer, ASan + UBSan) into build/fuzz
# first. Each fuzzer keeps its corpus in build/fuzz/corpus/FUZZER, seeded from the scenes and
# meshes of the repository, and writes what it finds to build/fuzz/findings/FUZZER/. The exit
# status is 1 when any fuzzer found something. See docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/../.."

seconds=${1:-60}
shift || true
fuzzers=("$@")
[ ${#fuzzers[@]} -gt 0 ] || fuzzers=(scene mesh_obj mesh_ply mesh_stl)

[ -f build/fuzz/build.ninja ] || cmake --preset fuzz
cmake --build --preset fuzz

# The seeds: the files themselves, copied (not kept twice in the repository).
seeds() {
    case "$1" in
        scene) find scenes tests/data tests/fuzz/seeds -name '*.yaml' ;;
        mesh_*) find tests/data tests/fuzz/seeds -name "*.${1#mesh_}" ;;
    esac
}

status=0
for fuzzer in "${fuzzers[@]}"; do
    binary=build/fuzz/bin/weft_fuzz_$fuzzer
    corpus=build/fuzz/corpus/$fuzzer
    findings=build/fuzz/findings/$fuzzer
    mkdir -p "$corpus" "$findings"
    seeds "$fuzzer" | while read -r seed; do
        cp "$seed" "$corpus/seed_$(echo "$seed" | tr '/' '_')"
    done
    dictionary=tests/fuzz/${fuzzer}.dict
    options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
             -artifact_prefix="$findings/")
    [ -f "$dictionary" ] && options+=(-dict="$dictionary")
    echo "== $fuzzer: $seconds s, corpus $corpus ($(ls "$corpus" | wc -l) files)"
    # LeakSanitizer checks every input; the suppressions are the asan suite's (leaks of
    # system libraries only, each with its reason).
    if ! ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
         LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp} \
         UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
         "$binary" "${options[@]}" "$corpus"; then
        echo "== $fuzzer found something: $findings" >&2
        status=1
    fi
done
exit $status
