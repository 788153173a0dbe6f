#!/bin/sh
# SPDX-License-Identifier: MIT
# A consumer written only from the README: the project of its "Using brdfbake from another
# project" section (readme_project.py writes it; examples/consumer must be the same text), built
# against brdfbake installed in a temporary prefix, configured with nothing but CMAKE_PREFIX_PATH.
# Checks the build step (the first build bakes, a second does not, deleting a baked file or
# touching the recipe re-bakes), the golden test (fails without golden/, the documented
# tables_update_golden creates it, passes, fails when one bit of one float in the golden KTX2's
# data flips, naming the file and the update command, passes after the update again), and the
# engine (the header compiled in) and the in-process tool (the build step's bytes).
# Usage: consumer_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 source=$2 work=$3
fail() { echo "consumer test: $*" >&2; exit 1; }
. "$source/tests/install/readme_setup.sh"
# The examples' golden copy is what this brdfbake bakes (it is the first thing a user runs).
"$prefix/bin/brdfbake" bake "$source/examples/consumer/tables.toml" --check "$source/examples/consumer/golden" -q >"$work/example-golden.log" 2>&1 ||
  fail "examples/consumer/golden is stale: $(cat "$work/example-golden.log")"

cd "$work/src"
cmake -S . -B build -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log" 2>&1 || fail "configuring failed (see $work/configure.log)"
bakes() { cmake --build build 2>&1 | tee "$work/last-build.log" | grep -c "brdfbake: baking tables" || true; }

[ "$(bakes)" = 1 ] || fail "the first build did not bake (see $work/last-build.log)"
for f in dfg.ktx2 dfg.exr dfg.h manifest.json; do [ -f "build/tables/$f" ] || fail "no build/tables/$f"; done
[ "$(bakes)" = 0 ] || fail "a second build baked again"
rm build/tables/dfg.ktx2
[ "$(bakes)" = 1 ] && [ -f build/tables/dfg.ktx2 ] || fail "deleting dfg.ktx2 did not re-bake it"
sleep 1
touch tables.toml
[ "$(bakes)" = 1 ] || fail "touching the recipe did not re-bake"
[ "$(bakes)" = 0 ] || fail "the build after the re-bake baked again"

golden_test() { ctest --test-dir build -R '^tables[.]golden$' --output-on-failure >"$work/ctest-$1.log" 2>&1; }
! golden_test none || fail "the golden test passed without a golden directory"
grep -q -- "--update" "$work/ctest-none.log" || fail "the failing golden test does not say how to create golden/ (see $work/ctest-none.log)"
cmake --build build --target tables_update_golden >"$work/update-1.log" 2>&1 || fail "tables_update_golden failed (see $work/update-1.log)"
grep -q "golden/dfg.ktx2: created" "$work/update-1.log" || fail "tables_update_golden did not say it created dfg.ktx2 (see $work/update-1.log)"
golden_test fresh || fail "the golden test failed on fresh tables (see $work/ctest-fresh.log)"
grep -q "tables.golden .*Passed" "$work/ctest-fresh.log" || fail "no passing tables.golden test"

# One bit of one float in the KTX2's level data (not its header): bit 22, the highest mantissa
# bit, of the float at the middle of the data: it moves the value by a quarter or more of itself.
python3 - golden/dfg.ktx2 <<'PY' || fail "could not flip a bit in golden/dfg.ktx2"
import struct, sys
path = sys.argv[1]
b = bytearray(open(path, "rb").read())
offset, length = struct.unpack_from("<QQ", b, 80)  # levelIndex[0]: byteOffset, byteLength (KTX 2.0 s. 3.9.7)
at = offset + (length // 8) * 4
before = struct.unpack_from("<f", b, at)[0]
b[at + 2] ^= 1 << 6
print(f"flipped bit 22 of the float at byte {at}: {before!r} -> {struct.unpack_from('<f', b, at)[0]!r}")
open(path, "wb").write(b)
sys.exit(0 if before != 0 else 1)
PY
! golden_test flipped || fail "the golden test passed after a golden bit flipped"
grep -q "dfg.ktx2" "$work/ctest-flipped.log" || fail "the failing golden test does not name dfg.ktx2 (see $work/ctest-flipped.log)"
grep -q -- "--check $work/src/golden --update" "$work/ctest-flipped.log" || fail "the failing golden test does not print the update command"
cmake --build build --target tables_update_golden >"$work/update-2.log" 2>&1 || fail "the second update failed (see $work/update-2.log)"
grep -q "golden/dfg.ktx2: updated: A: 1 value beyond tolerance" "$work/update-2.log" || fail "the update did not say how dfg.ktx2 changed (see $work/update-2.log)"
grep -q "golden/dfg.exr: unchanged" "$work/update-2.log" || fail "the update did not say dfg.exr is unchanged (see $work/update-2.log)"
golden_test updated || fail "the golden test failed after the update (see $work/ctest-updated.log)"

build/my_engine >"$work/engine.log" || fail "my_engine failed"
grep -q "^32x32 NoV: .*, roughness: .*: A = 0[.][0-9]" "$work/engine.log" || fail "my_engine printed: $(cat "$work/engine.log")"
build/my_tool tables.toml "$work/lib" >"$work/tool.log" 2>&1 || fail "my_tool failed: $(cat "$work/tool.log")"
for f in dfg.ktx2 dfg.exr dfg.h; do cmp -s "$work/lib/$f" "build/tables/$f" || fail "my_tool's $f differs from the build step's"; done
echo "consumer test: the README's project built; re-baked only when needed; the golden test failed without golden/ and on a flipped bit, passed after each update"
