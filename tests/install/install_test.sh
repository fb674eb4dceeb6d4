#!/usr/bin/env bash
# The install and the Debian packages, used from outside the build tree (ctest: install.package).
#   bash tests/install/install_test.sh BUILD_DIR SOURCE_DIR
# 1. `cmake --install` into a temporary prefix, which is then moved: nothing may depend on the
#    prefix it was installed to; checks the layout and that the data are the source tree's.
# 2. `cpack -G DEB`: the packages' file lists (everything under /usr, nothing under
#    /usr/local; copyright, changelog.Debian.gz, man pages), versions and dependencies;
#    lintian reports no error, and only the warnings docs/install.md lists with a reason;
#    `dpkg -x` unpacks both into a throw-away root.
# 3. Builds tests/install/consumer (users of mm::control, and of mm::sim and mm::scenario)
#    against the moved install with find_package(mmsim), with the default compiler flags.
# 4. Hides the source tree's models/, scenarios/ and tools/ (empty tmpfs in a private mount
#    namespace, where the kernel allows one), then: the consumer computes the EE pose from the
#    installed URDF, the testbed consumer loads the installed MJCF; mmsim from the moved prefix
#    and the DEB's /usr/bin/mmsim each read their own model (a broken copy makes them fail,
#    naming that copy); the first runs an installed scenario and `reproduce --seeds 1`, the
#    DEB's `--help` and a 1 s scenario; the Python module imports and runs from the moved
#    prefix and from the DEB's /usr/lib/python3/dist-packages.
# The temporary folder is removed on every exit, failures included.
set -euo pipefail

if (($# != 2)); then
  echo "usage: $0 BUILD_DIR SOURCE_DIR" >&2
  exit 2
fi
# A private mount namespace for step 4 (util-linux unshare makes mounts private by default).
if [[ ${MMSIM_INSTALL_TEST_NAMESPACE:-} != 1 ]] && unshare --mount true 2>/dev/null; then
  exec env MMSIM_INSTALL_TEST_NAMESPACE=1 unshare --mount bash "$0" "$@"
fi

build=$(realpath "$1")
source=$(realpath "$2")
tmp=$(realpath "$(mktemp -d "${TMPDIR:-/tmp}/mmsim_install_test.XXXXXX")")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
cd "$tmp"  # nothing relative may resolve into the build tree, where ctest starts this
# Nothing from ctest's or the caller's environment may point a program at a data folder.
unset MMSIM_DATA_DIR MMSIM_SOURCE_DIR MMSIM_BINARY_DIR
prefix=$tmp/prefix
data=$prefix/share/mmsim
scenario_rel=scenarios/examples/figure8_manipulability.yaml

step() { echo "install_test: $*"; }
fail() {
  echo "install_test: FAIL: $*" >&2
  exit 1
}
# run LOG CMD...: runs CMD with its output in $tmp/LOG, shown when it fails.
run() {
  local log=$tmp/$1
  shift
  local rc=0
  "$@" >"$log" 2>&1 || rc=$?
  if ((rc != 0)); then
    cat "$log" >&2
    fail "$* (exit $rc)"
  fi
}

install_and_move() {
  step "cmake --install into a temporary prefix, then moved to $prefix"
  run install.log cmake --install "$build" --prefix "$tmp/stage"
  mv "$tmp/stage" "$prefix"
  local f
  for f in bin/mmsim include/mm/control/robot_model.h include/mm/sim/world.h \
    include/mm/scenario/scenario.h share/mmsim/models/ur10_ridgeback.urdf \
    share/mmsim/models/ur10_ridgeback.xml share/mmsim/tools/report.py "$scenario_rel"; do
    f=${f/#scenarios/share/mmsim/scenarios}
    [[ -e $prefix/$f ]] || fail "$f is not installed"
  done
  for f in libmm_control.a libmm_sim.a libmm_scenario.a mmsimConfig.cmake \
    mmsimConfigVersion.cmake mmsimTargets.cmake FindMuJoCo.cmake; do
    [[ -n $(find "$prefix" -name "$f") ]] || fail "$f is not installed"
  done
  diff -r "$source/models" "$data/models" || fail "share/mmsim/models is not the source's models/"
  diff -r "$source/scenarios" "$data/scenarios" || fail "share/mmsim/scenarios is not scenarios/"
  for f in "$source"/tools/*.py; do
    [[ $f == *_test.py ]] && continue  # the tools' own tests are not installed
    cmp "$f" "$data/tools/${f##*/}" || fail "share/mmsim/tools/${f##*/} is not tools/${f##*/}"
  done
  # The CMake package is relocatable: it names neither the build nor the source tree.
  local cmake_dir
  cmake_dir=$(dirname "$(find "$prefix" -name mmsimConfig.cmake)")
  if grep -rlF -e "$build" -e "$source" "$cmake_dir"; then
    fail "the installed CMake package names the build or source tree (files above)"
  fi
}

# The file list of a DEB, one path a line (./usr/...).
deb_files() { dpkg-deb -c "$1" | awk '{print $6}'; }

check_debs() {
  step "cpack -G DEB"
  run cpack.log cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/deb"
  deb=$(find "$tmp/deb" -maxdepth 1 -name 'mmsim_*.deb')
  dev=$(find "$tmp/deb" -maxdepth 1 -name 'mmsim-dev_*.deb')
  [[ -f $deb && -f $dev ]] || fail "cpack made no mmsim_*.deb and mmsim-dev_*.deb: $(ls "$tmp/deb")"
  deb_files "$deb" >"$tmp/deb.list"
  deb_files "$dev" >"$tmp/dev.list"
  # Debian Policy 9.1.2: /usr/local is the administrator's; a package installs under /usr.
  local outside
  outside=$(grep -hvE '^\./(usr/.*)?$' "$tmp/deb.list" "$tmp/dev.list" || true)
  [[ -z $outside ]] || fail "files outside /usr in the DEBs: $outside"
  outside=$(grep -hE '^\./usr/local(/|$)' "$tmp/deb.list" "$tmp/dev.list" || true)
  [[ -z $outside ]] || fail "files under /usr/local in the DEBs: $outside"
  local pattern
  for pattern in '/usr/bin/mmsim' '/usr/share/mmsim/models/ur10_ridgeback\.urdf' \
    '/usr/share/mmsim/models/ur10_ridgeback\.xml' '/usr/share/mmsim/scenarios/paper/table1/.*\.yaml' \
    '/usr/share/mmsim/scenarios/paper/fig6_force_regulation\.yaml' \
    '/usr/share/mmsim/tools/report\.py' '/usr/share/doc/mmsim/copyright' \
    '/usr/share/doc/mmsim/changelog\.Debian\.gz' '/usr/share/man/man1/mmsim\.1\.gz' \
    '/usr/share/man/man1/mmsim-run\.1\.gz' '/usr/share/man/man1/mmsim-study-run\.1\.gz'; do
    grep -qE "^\.$pattern\$" "$tmp/deb.list" || fail "${deb##*/} has no file matching $pattern"
  done
  for pattern in '/usr/include/mm/control/robot_model\.h' '/usr/lib/(.*/)?libmm_control\.a' \
    '/usr/lib/(.*/)?cmake/mmsim/mmsimConfig\.cmake' '/usr/share/doc/mmsim-dev/copyright' \
    '/usr/share/doc/mmsim-dev/changelog\.Debian\.gz'; do
    grep -qE "^\.$pattern\$" "$tmp/dev.list" || fail "${dev##*/} has no file matching $pattern"
  done
  # The version is the Debian changelog's last entry.
  local version control
  version=$(dpkg-parsechangelog -l "$source/packaging/debian/changelog" -S Version)
  control=$(dpkg-deb -f "$deb" Package Version Maintainer Depends)
  echo "$control"
  for pattern in 'Package: mmsim$' "Version: ${version//./\\.}\$" 'Maintainer: .+ <.+>' \
    'Depends: .*libmujoco2\.2\.2' 'Depends: .*libyaml-cpp' 'Depends: .*liburdfdom-model' \
    'Depends: .*python3'; do
    grep -qE "$pattern" <<<"$control" || fail "${deb##*/}: no '$pattern' in its control fields"
  done
  dpkg-deb -f "$dev" Depends | grep -qF "mmsim (= $version)" ||
    fail "${dev##*/} does not depend on mmsim (= $version): $(dpkg-deb -f "$dev" Depends)"
}

# lintian, Debian's package checker: no error, and no warning that docs/install.md does not
# list with its reason (a backquoted tag name in its lintian table).
run_lintian() {
  command -v lintian >/dev/null || fail "lintian is not installed (tools/setup.sh installs it)"
  step "lintian ${deb##*/} ${dev##*/}"
  local rc=0
  lintian --fail-on error --tag-display-limit 0 "$deb" "$dev" >"$tmp/lintian.log" 2>&1 || rc=$?
  cat "$tmp/lintian.log"
  ((rc == 0)) || fail "lintian reports errors (exit $rc; above)"
  local tag unlisted=()
  while read -r tag; do
    grep -qF "\`$tag\`" "$source/docs/install.md" || unlisted+=("$tag")
  done < <(sed -n 's/^W: [^:]*: \([a-z0-9+.-]*\).*/\1/p' "$tmp/lintian.log" | sort -u)
  ((${#unlisted[@]} == 0)) ||
    fail "lintian warnings that docs/install.md does not list with a reason: ${unlisted[*]}"
}

# The DEBs unpacked into a throw-away root, as dpkg would install them.
unpack_debs() {
  root=$tmp/root
  step "dpkg -x the DEBs into $root"
  dpkg -x "$deb" "$root"
  dpkg -x "$dev" "$root"
  # Every subcommand of mmsim has its page.
  local sub
  for sub in $(sed -n '/^Subcommands:/,/^$/s/^  \([a-z][a-z0-9-]*\) .*/\1/p' \
    <("$root/usr/bin/mmsim" --help)); do
    [[ -f $root/usr/share/man/man1/mmsim-$sub.1.gz ]] || fail "no man page for mmsim $sub"
  done
  zcat "$root/usr/share/man/man1/mmsim.1.gz" | grep -q '^\.TH MMSIM 1\|^\.TH MMSIM "1"' ||
    fail "usr/share/man/man1/mmsim.1.gz is not the man page of mmsim"
  cmp <(zcat "$root/usr/share/doc/mmsim/changelog.Debian.gz") "$source/packaging/debian/changelog" ||
    fail "changelog.Debian.gz is not packaging/debian/changelog"
  cmp "$root/usr/share/doc/mmsim-dev/copyright" "$source/packaging/debian/copyright" ||
    fail "mmsim-dev's copyright is not packaging/debian/copyright"
}

build_consumer() {
  step "the consumer of mm::control, built with find_package(mmsim) from $prefix"
  run consumer_configure.log cmake -S "$source/tests/install/consumer" -B "$tmp/consumer" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix"
  run consumer_build.log cmake --build "$tmp/consumer"
  # The pose from the source tree's URDF, to compare with the installed one's.
  MMSIM_DATA_DIR=$source "$tmp/consumer/consumer" >"$tmp/consumer_source.out" ||
    fail "the consumer failed on the source tree's URDF"
}

# mmsim-dev from the throw-away root: find_package(mmsim) finds every component there, whose
# imported libraries exist (CMake checks at generate time), and its data in the root's
# /usr/share/mmsim (configured only: building is what build_consumer checks).
configure_consumer_on_deb() {
  step "find_package(mmsim) from the DEBs' /usr (mmsim-dev)"
  run deb_consumer.log cmake -S "$source/tests/install/consumer" -B "$tmp/deb_consumer" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$root/usr"
  # flags.make spells the definition's quotes \".
  tr -d '\\' <"$tmp/deb_consumer/CMakeFiles/consumer.dir/flags.make" |
    grep -qF "CONSUMER_DATA_DIR=\"$root/usr/share/mmsim\"" ||
    fail "find_package(mmsim) from the DEBs does not give $root/usr/share/mmsim as mmsim_DATA_DIR"
  [[ -f $tmp/deb_consumer/CMakeFiles/testbed.dir/flags.make ]] ||
    fail "find_package(mmsim) from the DEBs gave no mm::scenario"
}

# Step 4 runs without the source tree's data: hidden under empty, read-only folders.
hide_source_data() {
  if [[ ${MMSIM_INSTALL_TEST_NAMESPACE:-} == 1 ]]; then
    local d
    for d in models scenarios tools; do
      mount -t tmpfs -o ro,size=64k mmsim_hidden "$source/$d" || fail "cannot hide $source/$d"
    done
    [[ -z $(ls -A "$source/models") ]] || fail "$source/models is still visible"
    step "the source tree's models/, scenarios/ and tools/ are hidden (private mount namespace)"
  else
    step "note: no private mount namespace here (unshare --mount failed), so the source tree's" \
      "data stay visible; the broken-model check below still shows what mmsim reads"
  fi
}

# Prints the value of "KEY: value" in file $1.
field() { sed -n "s/^$2: //p" "$1"; }

run_consumer() {
  step "the consumer computes the EE pose from the installed URDF"
  local out=$tmp/consumer_installed.out
  MMSIM_DATA_DIR=$data "$tmp/consumer/consumer" >"$out" || fail "the consumer failed: $(cat "$out")"
  cat "$out"
  [[ $(field "$out" "package data") == "$data" ]] || fail "mmsim_DATA_DIR is not $data"
  [[ $(field "$out" urdf) == "$data/models/ur10_ridgeback.urdf" ]] || fail "not the installed URDF"
  local pose
  pose=$(field "$out" "ee position")
  [[ $pose =~ ^-?[0-9]+\.[0-9]+\ -?[0-9]+\.[0-9]+\ -?[0-9]+\.[0-9]+$ ]] || fail "no EE pose: $pose"
  [[ $pose == "$(field "$tmp/consumer_source.out" "ee position")" ]] ||
    fail "the installed URDF gives the EE at $pose, the source tree's elsewhere"
  # Without MMSIM_DATA_DIR, a program outside the build tree gets the configured prefix (which
  # may hold no install): never the build or the source tree.
  "$tmp/consumer/consumer" >"$out" 2>&1 || true
  local dir
  dir=$(field "$out" "data dir")
  [[ -n $dir ]] || fail "the consumer printed no data dir: $(cat "$out")"
  [[ $dir != "$source"* && $dir != "$build"* ]] || fail "the consumer reads the build tree: $dir"

  step "a consumer of mm::sim and mm::scenario builds the default world from the installed MJCF"
  [[ -x $tmp/consumer/testbed ]] || fail "find_package(mmsim) gave no mm::scenario"
  MMSIM_DATA_DIR=$data "$tmp/consumer/testbed" >"$out" 2>&1 || fail "testbed: $(cat "$out")"
  cat "$out"
}

# expect_own_model MMSIM DATA: with DATA's MJCF broken, MMSIM fails naming that file, so it
# reads DATA and no other copy (the source tree's, another install's).
expect_own_model() {
  local mmsim=$1 mjcf=$2/models/ur10_ridgeback.xml
  mv "$mjcf" "$mjcf.good"
  echo '<mujoco model="broken"><worldbody>' >"$mjcf"
  if "$mmsim" run "$2/$scenario_rel" -o "$tmp/broken" --no-progress >"$tmp/broken.log" 2>&1; then
    fail "$mmsim ran with its model broken: it read another copy"
  fi
  grep -qF "$mjcf" "$tmp/broken.log" ||
    fail "the error does not name $mjcf: $(cat "$tmp/broken.log")"
  mv "$mjcf.good" "$mjcf"
}

run_mmsim() {
  local mmsim=$prefix/bin/mmsim
  step "mmsim from the moved prefix reads the installed model"
  expect_own_model "$mmsim" "$data"

  step "mmsim run $scenario_rel (installed)"
  run run.log "$mmsim" run "$data/$scenario_rel" -o "$tmp/run" --no-progress
  [[ -s $tmp/run/figure8_manipulability/metrics.csv ]] || fail "mmsim run wrote no metrics.csv"

  step "mmsim reproduce --seeds 1 (installed scenarios and tools)"
  local start=$SECONDS
  run reproduce.log "$mmsim" reproduce --seeds 1 -o "$tmp/repro" --no-progress
  step "reproduce --seeds 1 took $((SECONDS - start)) s"
  tail -n 3 "$tmp/reproduce.log"
  [[ -s $tmp/repro/report.md && -s $tmp/repro/runs.csv ]] || fail "reproduce wrote no report.md"
  if grep -q ',failed,' "$tmp/repro/runs.csv"; then fail "a reproduce run failed"; fi

  step "the DEB's /usr/bin/mmsim (unpacked) reads its /usr/share/mmsim"
  run deb_help.log "$root/usr/bin/mmsim" --help
  grep -q '^Usage: mmsim ' "$tmp/deb_help.log" || fail "mmsim --help: $(cat "$tmp/deb_help.log")"
  expect_own_model "$root/usr/bin/mmsim" "$root/usr/share/mmsim"
  run deb_run.log "$root/usr/bin/mmsim" run "$root/usr/share/mmsim/$scenario_rel" \
    --set duration_s=1 -o "$tmp/deb_run" --no-progress
  local out=$tmp/deb_run/figure8_manipulability
  [[ -s $out/metrics.csv ]] || fail "no metrics.csv from the DEB's mmsim"
  # 1 s at 125 Hz: the header and 125 or 126 rows (the initial state may have its own).
  local rows
  rows=$(wc -l <"$out/timeseries.csv")
  ((rows >= 126 && rows <= 127)) || fail "the DEB's 1 s run wrote $rows lines of timeseries.csv"
}

# python_runs DIR DATA LOG: Debian's python3 imports mmsim from DIR, which reads DATA, and runs
# an installed scenario for 0.4 s.
python_runs() {
  step "import mmsim from $1 and run an installed scenario"
  run "$3" env PYTHONPATH="$1" /usr/bin/python3 -c "
import os, sys, mmsim
module_dir, data = sys.argv[1:]
assert os.path.dirname(mmsim.__file__) == module_dir, mmsim.__file__
assert mmsim.data_dir() == data, mmsim.data_dir()
s = mmsim.load_scenario(data + '/$scenario_rel', overrides=['duration_s=0.4'])
r = mmsim.run(s)
assert r.status == 'ok' and r.ticks == 50, (r.status, r.ticks)
print('python: ok,', r.ticks, 'ticks, rms', r.metrics['rms_pos_err_mm'], 'mm')
" "$1" "$2"
  cat "$tmp/$3"
}

# The Python module, when the build made one: importable with Debian's python3 from the moved
# prefix and from the DEB's /usr/lib/python3/dist-packages (Debian's folder for packaged
# modules), reading the installed data (the source tree is hidden).
run_python() {
  [[ -n $(find "$build/python" -maxdepth 1 -name 'mmsim*.so' 2>/dev/null) ]] || {
    step "no Python module in this build (MMSIM_BUILD_PYTHON off): not checked"
    return
  }
  local so
  so=$(find "$prefix" -name 'mmsim*.so' -path '*dist-packages*')
  [[ -n $so ]] || fail "the Python module is not installed under $prefix/*/dist-packages"
  python_runs "$(dirname "$so")" "$data" python.log
  grep -qE '^\./usr/lib/python3/dist-packages/mmsim\..*\.so$' "$tmp/deb.list" ||
    fail "the DEB has no Python module in /usr/lib/python3/dist-packages"
  python_runs "$root/usr/lib/python3/dist-packages" "$root/usr/share/mmsim" deb_python.log
}

install_and_move
check_debs
run_lintian
unpack_debs
build_consumer
configure_consumer_on_deb
hide_source_data
run_consumer
run_mmsim
run_python
step "ok"
