#!/bin/sh
# SPDX-License-Identifier: MIT
# Baking needs only the tool: the README's project without my_tool (as its comment says), configured
# with the library's dependencies hidden (their CMake packages disabled, pkg-config given an empty
# search path), configures with a message naming them, bakes, and passes its golden test; with
# them hidden, COMPONENTS library fails naming them. COMPONENTS cli looks for none of them (the
# trace of the package's config shows no find_package or pkg_check_modules), while the default
# does.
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
for dep in TBB tomlplusplus nlohmann_json OpenEXR OpenColorIO libpng; do
  grep -q "brdfbake::brdfbake needs the development files of .*$dep" "$work/configure.log" || fail "the configure message does not name $dep (see $work/configure.log)"
done
cmake --build build >"$work/build.log" 2>&1 || fail "building failed (see $work/build.log)"
[ -f build/tables/dfg.ktx2 ] || fail "no build/tables/dfg.ktx2"
cmake --build build --target tables_update_golden >"$work/update.log" 2>&1 || fail "tables_update_golden failed (see $work/update.log)"
ctest --test-dir build --output-on-failure >"$work/ctest.log" 2>&1 || fail "the golden test failed (see $work/ctest.log)"
grep -q "tables.golden .*Passed" "$work/ctest.log" || fail "no passing tables.golden test"

# A project asking for a component, configured with and without the dependencies hidden.
component_project() {
  mkdir -p "$work/$1"
  printf '%s\n' "cmake_minimum_required(VERSION 3.25)" "project(component_$1 NONE)" \
    "find_package(brdfbake 0.1 REQUIRED $2)" "brdfbake_add_tables(TARGET tables RECIPE ../src/tables.toml OUTPUT_DIR tables)" \
    >"$work/$1/CMakeLists.txt"
}
component_project library "COMPONENTS library"
! hidden -S "$work/library" -B "$work/library/build" >"$work/library.log" 2>&1 || fail "COMPONENTS library configured without its dependencies"
tr -s ' \n' ' ' <"$work/library.log" | grep -q "needs the development files of .*OpenEXR" || fail "COMPONENTS library's failure does not name OpenEXR (see $work/library.log)"

searches() { grep -E 'brdfbakeConfig[.]cmake\([0-9]+\): +(find_package|pkg_check_modules)\(' "$1" | wc -l; }
component_project cli "COMPONENTS cli"
cmake -S "$work/cli" -B "$work/cli/build" -DCMAKE_PREFIX_PATH="$prefix" --trace-expand >"$work/cli.log" 2>&1 || fail "COMPONENTS cli failed (see $work/cli.log)"
[ "$(searches "$work/cli.log")" = 0 ] || fail "COMPONENTS cli looked for dependencies: $(grep -E 'find_package|pkg_check_modules' "$work/cli.log" | head -3)"
component_project default ""
cmake -S "$work/default" -B "$work/default/build" -DCMAKE_PREFIX_PATH="$prefix" --trace-expand >"$work/default.log" 2>&1 || fail "the default components failed (see $work/default.log)"
[ "$(searches "$work/default.log")" -ge 4 ] || fail "the trace shows no dependency search without COMPONENTS: the check above proves nothing"
echo "bake-only test: baked and checked without the library's dependencies; COMPONENTS cli looks for none of them"
