#!/usr/bin/env bash
# libFuzzer targets for the case-file reader and the CSV reader (issue 13), run for a fixed
# budget each. The fuzz targets and the sources they exercise (common/, casefile/) are compiled by
# clang with coverage (-fsanitize=fuzzer) plus AddressSanitizer and UBSan; the other vca libraries
# are linked from an existing GCC build (same libstdc++ ABI). Seeds: every bundled case file and
# CSV table. A crash, a sanitizer report or an exception other than InputError fails the run.
#
#   tests/fuzz/run.sh [BUILD_DIR (default build)] [SECONDS per target (default 60)]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
budget=${2:-60}
out=${build}/fuzz
mkdir -p "$out/obj" "$out/corpus_case" "$out/corpus_csv"
CXX=${CLANGXX:-clang++}
flags=(-std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined
       -DNDEBUG -Icasefile/src -I/usr/include/eigen3)
for d in */include graphics/*/include; do flags+=("-I$d"); done  # every module's headers
sources=(common/src/*.cpp casefile/src/*.cpp "${build}/casefile/material_library_data.cpp")
objs=()
for s in "${sources[@]}"; do
  o="$out/obj/$(echo "$s" | tr '/' '_').o"
  if [ ! -f "$o" ] || [ "$s" -nt "$o" ]; then
    "$CXX" "${flags[@]}" -fsanitize=fuzzer-no-link -c "$s" -o "$o"
  fi
  objs+=("$o")
done
# Every other vca library from the GCC build (common and casefile are compiled here, instrumented).
libs=()
for a in "${build}"/*/libvca_*.a "${build}"/graphics/*/libvca_*.a; do
  case "$(basename "$a")" in libvca_common.a|libvca_casefile.a|libvca_cli.a|libvca_test_support.a) ;; *) libs+=("$a") ;; esac
done
syslibs=(-lfmt -lnlopt -lcholmod -lamd -lcolamd -lsuitesparseconfig -lopenblas -lgmp -lmpfr -lpng -lstb -lpthread -ldl)
for t in case csv; do
  "$CXX" "${flags[@]}" -fsanitize=fuzzer "tests/fuzz/fuzz_${t}.cpp" "${objs[@]}" -Wl,--start-group "${libs[@]}" \
    -Wl,--end-group "${syslibs[@]}" -o "$out/fuzz_${t}"
done
cp cases/*.toml cases/examples/*.toml cases/materials/library.toml tests/browser/*.toml "$out/corpus_case/" 2>/dev/null || true
cp cases/materials/*.csv "$out/corpus_csv/"
status=0
for t in case csv; do
  echo "== fuzz_${t}: ${budget} s"
  log="$out/fuzz_${t}.log"
  if ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$out/fuzz_${t}" -seed=1 -max_total_time="$budget" -max_len=16384 -timeout=10 -rss_limit_mb=4096 \
      -artifact_prefix="$out/" -print_final_stats=1 "$out/corpus_${t}" > "$log" 2>&1; then
    grep -E "^stat::(number_of_executed_units|new_units_added)|^Done" "$log" || true
  else
    echo "fuzz_${t} FAILED (artifact in $out/):"
    grep -E "ERROR|runtime error|SUMMARY|#[0-9]+ .* in vca::|Test unit written" "$log" | head -n 30
    status=1
  fi
done
exit $status
