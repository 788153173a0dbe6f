#!/bin/sh
# SPDX-License-Identifier: MIT
# What a brdfbake process loads before its first texel (issue 15's start-up): the tool links no
# shared C++ library (its C++ runtime is static; oneTBB, OpenColorIO and OpenImageIO are modules,
# OpenEXR is used through its C core, toml++ is compiled in), and a one-thread bake of a small
# table dlopen()s no module at all.
# Usage: linked_libraries_test.sh BRDFBAKE WORK_DIR
set -eu
tool=$1 work=$2
fail() { echo "start-up test: $*" >&2; exit 1; }
needed=$(readelf -d "$tool" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
for lib in $needed; do
  case $lib in
    libstdc++*|libtbb*|libOpenEXR-*|libIex*|libIlmThread*|libImath*|libtomlplusplus*|libOpenColorIO*|libOpenImageIO*)
      fail "the tool links $lib (needed: $(echo $needed))" ;;
  esac
done
mkdir -p "$work"
printf '[output]\ndir = "%s/out"\n[[table]]\nname = "dfg"\nkind = "dfg"\nsize = [2, 2]\nformats = ["exr"]\n' "$work" >"$work/t.toml"
LD_DEBUG=files "$tool" bake -j1 -q "$work/t.toml" 2>"$work/ld.log" || fail "the bake failed (see $work/ld.log)"
[ -f "$work/out/dfg.exr" ] || fail "no $work/out/dfg.exr"
if grep -q 'file=.*libbrdfbake_.*dlopen' "$work/ld.log"; then
  fail "a one-thread 2x2 bake loaded a module: $(grep 'file=.*libbrdfbake_.*dlopen' "$work/ld.log" | head -1)"
fi
echo "start-up test: links $(echo $needed); a -j1 2x2 bake loads no module"
