#!/bin/sh
# Build Simbody's libraries from Debian's own source package, with -DNDEBUG, into the build tree.
#
#   tools/simbody-release.sh OUT [OPT]
#
# OUT (e.g. build/simbody-release) receives everything: apt/ (a private sources list, state and
# cache: the machine's apt configuration is read, never changed), src/ (the unpacked source),
# build/ and install/ (the libraries, headers and SimbodyConfig.cmake). OPT is the optimisation
# flag (default -O3). Debian's libsimbody-dev is built without NDEBUG; this build defines it,
# so a client linked against it must define NDEBUG too (simbody issue #701): configure the
# project with -DCPGWALK_SIMBODY_DIR=OUT/install, which does that.
set -eu

out=${1:?usage: tools/simbody-release.sh OUT [OPT]}
opt=${2:--O3}
mkdir -p "$out"
out=$(cd "$out" && pwd)
apt_dir=$out/apt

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

echo "simbody-release: building the libraries with $opt -DNDEBUG (several minutes on 2 cores)"
launcher=""
command -v ccache >/dev/null && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache"
# shellcheck disable=SC2086
# build type None: simbody forces its own Release flags (-O2), None takes ours as given
cmake -S "$src" -B "$out/build" -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_FLAGS="$opt -DNDEBUG" -DCMAKE_C_FLAGS="$opt -DNDEBUG" \
  -DCMAKE_INSTALL_PREFIX="$out/install" -DBUILD_VISUALIZER=OFF -DBUILD_EXAMPLES=OFF \
  -DBUILD_TESTING=OFF -DBUILD_STATIC_LIBRARIES=OFF -DINSTALL_DOCS=OFF $launcher \
  -DSIMBODY_VISUALIZER_INSTALL_DIR="$out/install/libexec/simbody"  # debian patch 0001 needs it
nice cmake --build "$out/build" -j"${JOBS:-2}"
cmake --install "$out/build" >/dev/null
printf 'simbody %s from Debian source, %s -DNDEBUG\n' "$version" "$opt" >"$out/install/FLAGS"
echo "simbody-release: installed in $out/install"
