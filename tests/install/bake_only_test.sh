#!/bin/sh
# SPDX-License-Identifier: MIT
# Baking needs only the tool: the README's project without my_tool (as its comment says), configured
# with the library's dependencies hidden (their CMake packages disabled, pkg-config given an empty
# search path), configures with a message naming them, bakes, and passes its golden test; with
# them hidden, COMPONENTS library fails naming them. COMPONENTS cli looks for none of them (the
# trace of the package's config shows no find_package or pkg_check_modules), while the default
# does; such a project bakes PRESET ue4 from a subdirectory, whose golden test ctest finds from the
# top once ue4_tables_update_golden has made golden/; with BUILD_TESTING OFF it has no test.
# Usage: bake_only_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 source=$2 work=$3
fail() { echo "bake-only test: $*" >&2; exit 1; }
. "$source/tests/install/readme_setup.sh"
mkdir -p "$work/empty"
cd "$work/src"
sed -i '/my_tool/d' CMakeLists.txt

hidden() {
  PKG_CONFIG_LIBDIR=$work/empty PKG_CONFIG_PATH='' cmake -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_DISABLE_FIND_PACKAGE_TBB=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_tomlplusplus=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON "$@"
}
hidden -S . -B build >"$work/configure.log" 2>&1 || fail "configuring without the library's dependencies failed (see $work/configure.log)"
for dep in nlohmann_json OpenEXR libpng; do
  grep -q "brdfbake::brdfbake needs the development files of .*$dep" "$work/configure.log" || fail "the configure message does not name $dep (see $work/configure.log)"
done
cmake --build build >"$work/build.log" 2>&1 || fail "building failed (see $work/build.log)"
[ -f build/tables/dfg.ktx2 ] || fail "no build/tables/dfg.ktx2"
cmake --build build --target tables_update_golden >"$work/update.log" 2>&1 || fail "tables_update_golden failed (see $work/update.log)"
ctest --test-dir build --output-on-failure >"$work/ctest.log" 2>&1 || fail "the golden test failed (see $work/ctest.log)"
grep -q "tables.golden .*Passed" "$work/ctest.log" || fail "no passing tables.golden test"

# A project asking for a component; with COMPONENTS cli it bakes the preset ue4 from a
# subdirectory, whose golden test ctest must find from the top.
component_project() {
  mkdir -p "$work/$1/engine"
  printf '%s\n' "cmake_minimum_required(VERSION 3.25)" "project(component_$1 NONE)" \
    "find_package(brdfbake 0.1 REQUIRED $2)" "add_subdirectory(engine)" >"$work/$1/CMakeLists.txt"
  echo "brdfbake_add_tables(TARGET ue4_tables PRESET ue4 OUTPUT_DIR tables GOLDEN golden)" >"$work/$1/engine/CMakeLists.txt"
}
component_project library "COMPONENTS library"
! hidden -S "$work/library" -B "$work/library/build" >"$work/library.log" 2>&1 || fail "COMPONENTS library configured without its dependencies"
tr -s ' \n' ' ' <"$work/library.log" | grep -q "needs the development files of .*OpenEXR" ||
  fail "COMPONENTS library's failure does not name OpenEXR (see $work/library.log)"

searches() { grep -E 'brdfbakeConfig[.]cmake\([0-9]+\): +(find_package|pkg_check_modules)\(' "$1" | wc -l; }
component_project cli "COMPONENTS cli"
cmake -S "$work/cli" -B "$work/cli/build" -DCMAKE_PREFIX_PATH="$prefix" --trace-expand >"$work/cli.log" 2>&1 || fail "COMPONENTS cli failed (see $work/cli.log)"
[ "$(searches "$work/cli.log")" = 0 ] || fail "COMPONENTS cli looked for dependencies: $(grep -E 'find_package|pkg_check_modules' "$work/cli.log" | head -3)"
component_project default ""
cmake -S "$work/default" -B "$work/default/build" -DCMAKE_PREFIX_PATH="$prefix" --trace-expand >"$work/default.log" 2>&1 || fail "the default components failed (see $work/default.log)"
[ "$(searches "$work/default.log")" -ge 4 ] || fail "the trace shows no dependency search without COMPONENTS: the check above proves nothing"

cmake --build "$work/cli/build" >"$work/cli-build.log" 2>&1 || fail "baking the preset failed (see $work/cli-build.log)"
grep -q '"preset": "ue4"' "$work/cli/build/engine/tables/manifest.json" || fail "the manifest does not name the preset ue4"
[ -f "$work/cli/build/engine/tables/PreIntegratedGF.ktx2" ] || fail "no PreIntegratedGF.ktx2 from PRESET ue4"
cmake --build "$work/cli/build" --target ue4_tables_update_golden >"$work/cli-update.log" 2>&1 || fail "ue4_tables_update_golden failed"
ctest --test-dir "$work/cli/build" >"$work/cli-ctest.log" 2>&1 || fail "the preset's golden test failed (see $work/cli-ctest.log)"
grep -q "ue4_tables.golden .*Passed" "$work/cli-ctest.log" || fail "ctest at the top did not run the subdirectory's golden test (see $work/cli-ctest.log)"
cmake -S "$work/cli" -B "$work/cli/off" -DCMAKE_PREFIX_PATH="$prefix" -DBUILD_TESTING=OFF >"$work/cli-off.log" 2>&1 || fail "BUILD_TESTING=OFF failed"
grep -q "BUILD_TESTING is OFF, so no test ue4_tables.golden" "$work/cli-off.log" || fail "no message that BUILD_TESTING OFF leaves out the golden test"
ctest --test-dir "$work/cli/off" -N | grep -q "Total Tests: 0" || fail "BUILD_TESTING=OFF still added the golden test"
echo "bake-only test: baked and checked without the library's dependencies; COMPONENTS cli looks for none of them and bakes a preset"
