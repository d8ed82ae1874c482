#!/bin/sh
# Build Simbody's libraries from Debian's own source package, with -DNDEBUG and the fastest
# flags that keep every floating-point result, into the build tree.
#
#   tools/simbody-release.sh OUT [OPT]
#
# OUT (e.g. build/simbody-release) receives everything: apt/ (a private sources list, state and
# cache: the machine's apt configuration is read, never changed), src/ (the unpacked source),
# build/ (the objects and the walk's profile), profile/ (the project's program built against
# the instrumented libraries, to make that profile) and install/ (the static libraries, headers,
# SimbodyConfig.cmake, FLAGS and cpgwalk-simbody.cmake). OPT is the optimisation level
# (default -O3).
#
# The libraries are static, so that the program's link can optimise across them (link-time
# optimisation: SimTKcommon's State accessors inlined into Simbody's realize), and they are
# built twice: once instrumented (-fprofile-generate), which the project's `cpgwalk walk` then
# runs for 10 simulated seconds, and once with that profile (-fprofile-use) and -flto. On a
# host whose CPU has x86-64-v3 (AVX2, FMA) the code is compiled for it, with floating-point
# contraction off (-ffp-contract=off) so that no fused multiply-add rounds differently from the
# baseline's separate multiply and add; GCC vectorises nothing that reorders a sum without
# -ffast-math, so every result stays the same to the bit (checked: the reference logs, the
# figures). SIMBODY_MARCH=none keeps the x86-64 baseline; SIMBODY_PGO=0 skips the profile.
#
# Debian's libsimbody-dev is built without NDEBUG; this build defines it, so a client linked
# against it must define NDEBUG too (simbody issue #701): configure the project with
# -DCPGWALK_SIMBODY_DIR=OUT/install, which does that (and reads cpgwalk-simbody.cmake for the
# link-time optimisation of the programs that walk).
set -eu

out=${1:?usage: tools/simbody-release.sh OUT [OPT]}
opt=${2:--O3}
project=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
apt_dir=$out/apt
jobs=${JOBS:-2}

# the same source version as the installed package
version=$(dpkg-query -W -f='${Version}' libsimbody-dev 2>/dev/null || true)
[ -n "$version" ] || { echo "simbody-release: libsimbody-dev is not installed (make deps)" >&2; exit 2; }
command -v dpkg-source >/dev/null || { echo "simbody-release: dpkg-source is missing (apt-get install dpkg-dev)" >&2; exit 2; }

# private sources: the system's own entries, with deb-src added
rm -rf "$apt_dir/sources.list.d"
mkdir -p "$apt_dir/sources.list.d" "$apt_dir/state/lists/partial" "$apt_dir/cache/archives/partial"
: >"$apt_dir/sources.list"
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [ -f "$f" ] || continue
  sed -n 's/^[[:space:]]*deb\([[:space:]]\)/deb-src\1/p' "$f" >>"$apt_dir/sources.list"
  grep -E '^[[:space:]]*deb[[:space:]]' "$f" >>"$apt_dir/sources.list" || true
done
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  sed 's/^\(Types:.*\<deb\>\)\([^-]\|$\)/\1 deb-src\2/; /^Types:/s/deb-src\(.*\)deb-src/deb-src\1/' "$f" \
    >"$apt_dir/sources.list.d/$(basename "$f")"
done
[ "$(id -u)" = 0 ] && id _apt >/dev/null 2>&1 && chown -R _apt "$apt_dir/state/lists/partial" "$apt_dir/cache/archives/partial"

apt_opts="-o Dir::Etc::SourceList=$apt_dir/sources.list -o Dir::Etc::SourceParts=$apt_dir/sources.list.d
 -o Dir::State=$apt_dir/state -o Dir::State::status=/var/lib/dpkg/status -o Dir::Cache=$apt_dir/cache"

src=$out/src/simbody-$(echo "$version" | sed 's/^[0-9]*://; s/-[^-]*$//')
if [ ! -f "$src/CMakeLists.txt" ]; then
  echo "simbody-release: fetching simbody $version (private apt state in $apt_dir)"
  # shellcheck disable=SC2086
  apt-get -q $apt_opts update
  mkdir -p "$out/src"
  chmod a+rwx "$out/src"  # the _apt download sandbox writes here
  # shellcheck disable=SC2086
  (cd "$out/src" && apt-get -q $apt_opts source "simbody=$version")
fi

# the instruction set: x86-64-v3 where both the CPU and the compiler have it
march=""
case "${SIMBODY_MARCH:-auto}" in
  none) ;;
  auto)
    if [ "$(uname -m)" = x86_64 ] &&
       /lib64/ld-linux-x86-64.so.2 --help 2>/dev/null | grep -q 'x86-64-v3 (supported' &&
       echo 'int main(){}' | ${CXX:-c++} -x c++ -march=x86-64-v3 -o /dev/null - 2>/dev/null; then
      march="-march=x86-64-v3"
    fi ;;
  *) march="-march=$SIMBODY_MARCH" ;;
esac
base="$opt -DNDEBUG $march -ffp-contract=off"

# configure (again) the one build folder with the given flags; the objects stay in the same
# place between the two builds, which is where -fprofile-use finds each object's profile
configure() {
  # shellcheck disable=SC2086
  # build type None: simbody forces its own Release flags (-O2), None takes ours as given
  cmake -S "$src" -B "$out/build" -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_CXX_FLAGS="$1" -DCMAKE_C_FLAGS="$1" -DCMAKE_EXE_LINKER_FLAGS="$2" \
    -DCMAKE_AR="$(command -v gcc-ar)" -DCMAKE_RANLIB="$(command -v gcc-ranlib)" \
    -DCMAKE_INSTALL_PREFIX="$out/install" -DBUILD_VISUALIZER=OFF -DBUILD_EXAMPLES=OFF \
    -DBUILD_TESTING=OFF -DBUILD_DYNAMIC_LIBRARIES=OFF -DBUILD_STATIC_LIBRARIES=ON \
    -DINSTALL_DOCS=OFF \
    -DSIMBODY_VISUALIZER_INSTALL_DIR="$out/install/libexec/simbody" >/dev/null  # debian patch 0001 needs it
}
build_install() {
  nice cmake --build "$out/build" -j"$jobs"
  rm -rf "$out/install"
  cmake --install "$out/build" >/dev/null
}
# which Simbody the project is told it has (CMakeLists.txt reads both files)
describe() {
  printf 'simbody %s from Debian source, static, %s\n' "$version" "$1" >"$out/install/FLAGS"
  printf '# written by tools/simbody-release.sh\n%s\n' "$2" >"$out/install/cpgwalk-simbody.cmake"
}

rm -f "$out/install/FLAGS"  # until the end: the Makefile's sign that the build is complete
if [ "${SIMBODY_PGO:-1}" = 1 ]; then
  echo "simbody-release: 1/3 the libraries instrumented ($base -fprofile-generate; several minutes on 2 cores)"
  find "$out/build" -name '*.gcda' -delete 2>/dev/null || true
  configure "$base -fprofile-generate" "-fprofile-generate"
  build_install
  describe "$base -fprofile-generate (instrumented, for the profile only)" \
    "add_link_options(-fprofile-generate)"
  echo "simbody-release: 2/3 the walk's profile (cpgwalk walk, 10 s, built in $out/profile)"
  cmake -S "$project" -B "$out/profile" -DCMAKE_BUILD_TYPE=Release \
    -DCPGWALK_SIMBODY_DIR="$out/install" >/dev/null
  nice cmake --build "$out/profile" --target cpgwalk -j"$jobs" >/dev/null
  "$out/profile/cpgwalk" walk --duration 10 --out "$out/profile/walk.csv" \
    --summary "$out/profile/walk.json" --quiet
  rm -f "$out/install/FLAGS"
  use="-fprofile-use -fprofile-partial-training -Wno-missing-profile"
  step=3/3
else
  use=""
  step=1/1
fi
final="$base $use -flto=auto -ffat-lto-objects"
echo "simbody-release: $step the libraries ($final)"
configure "$final" ""
build_install
describe "$final" "set(CPGWALK_SIMBODY_LTO_FLAGS \"$opt $march -ffp-contract=off -flto=auto\")"
echo "simbody-release: installed in $out/install"
