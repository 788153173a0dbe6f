# SPDX-License-Identifier: MIT
# Sourced by the tests of the README's consumer project (consumer_test.sh, bake_only_test.sh), with
# build, source, work and fail() set: empties WORK_DIR, installs brdfbake into $work/prefix and
# writes the README's project into $work/src (readme_project.py).
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
python3 "$source/tests/install/readme_project.py" "$source" "$work/src" || fail "the README's project (see above)"
