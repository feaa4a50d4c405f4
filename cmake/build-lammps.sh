#!/usr/bin/env bash
# Build (once) the LAMMPS this package runs in, into a cache outside the checkout.
#
# The build is keyed by the LAMMPS version and a hash of its options, so fresh clones and
# repeated CI runs reuse it. A tree given with LAMMPS_SOURCE_DIR is used as it is; otherwise the
# pinned Debian source is fetched (fetch-lammps-source.sh).
#
# With --package <the package's src/ folder>, the styles are compiled into LAMMPS instead
# of being loaded as a plugin: a copy of the tree (hard links, next to it in the cache) gets the
# package folder src/PYROCRACK and PYROCRACK in cmake/CMakeLists.txt's list of packages, as a
# package merged upstream would; the styles' sources (every *.h and *.cpp of the folder except
# the plugin's loader pyrocrackplugin.cpp and creators pyrocrack_styles.cpp) are copied in on
# every call and the build is brought up to date (seconds when nothing changed).
#
# usage: build-lammps.sh [--package <package-src-dir>] <cache-dir> [lammps-source-dir]
# prints the build directory (holding lmp and liblammps.so) on its last line.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
usage="usage: build-lammps.sh [--package <package-src-dir>] <cache-dir> [lammps-source-dir]"
package_src=""
if [ "${1:-}" = --package ]; then
  package_src=${2:?$usage}
  shift 2
fi
cache=${1:?$usage}
src=${2:-}
[ -n "$src" ] || src=$("$here/fetch-lammps-source.sh" "$cache" | tail -n1)
[ -f "$src/src/version.h" ] || { echo "build-lammps: $src is not a LAMMPS source tree (no src/version.h)" >&2; exit 1; }

options=(
  -D CMAKE_BUILD_TYPE=Release
  -D BUILD_MPI=on -D BUILD_OMP=off -D BUILD_SHARED_LIBS=on -D LAMMPS_SIZES=smallbig
  -D PKG_PLUGIN=on -D PKG_MOLECULE=on -D PKG_BPM=on -D PKG_EXTRA-FIX=on
  -D WITH_JPEG=off -D WITH_PNG=off -D WITH_FFMPEG=off -D WITH_GZIP=on
  -D DOWNLOAD_POTENTIALS=off -D BUILD_TOOLS=off
)

package_sources() {
  find "$package_src" -maxdepth 1 -type f \( -name '*.h' -o -name '*.cpp' \) \
    ! -name pyrocrackplugin.cpp ! -name pyrocrack_styles.cpp | sort
}

# the tree with the package folder: made once, as a hard-linked copy of the plain tree
make_package_tree() {
  local plain=$1 tree=$2 tmp
  [ -f "$tree/cmake/CMakeLists.txt" ] && return 0
  tmp="$tree.tmp.$$"
  rm -rf "$tmp"
  cp -al "$plain" "$tmp"
  rm "$tmp/cmake/CMakeLists.txt"    # a new file, not an edit through the hard link
  sed 's/^set(STANDARD_PACKAGES$/&\n  PYROCRACK/' "$plain/cmake/CMakeLists.txt" > "$tmp/cmake/CMakeLists.txt"
  grep -q '^  PYROCRACK$' "$tmp/cmake/CMakeLists.txt" ||
    { echo "build-lammps: no 'set(STANDARD_PACKAGES' list in $plain/cmake/CMakeLists.txt" >&2; exit 1; }
  mkdir "$tmp/src/PYROCRACK"
  mv "$tmp" "$tree"
}

# run_style quasistatic factorises with CHOLMOD (libsuitesparse-dev): its header is on the
# system's include path (suitesparse/cholmod.h), its library is linked to LAMMPS by a block at the
# end of the tree's own cmake/CMakeLists.txt (a file of the copy, not a hard link), added once
link_package_libraries() {
  local file=$1/cmake/CMakeLists.txt
  grep -q '^# PYROCRACK: CHOLMOD for run_style quasistatic$' "$file" && return 0
  cat >> "$file" <<'CMAKE'
# PYROCRACK: CHOLMOD for run_style quasistatic
if(PKG_PYROCRACK)
  find_library(PYROCRACK_CHOLMOD cholmod REQUIRED)
  target_link_libraries(lammps PRIVATE ${PYROCRACK_CHOLMOD})
endif()
CMAKE
}

# copy what changed (unchanged files keep their time stamps, so make rebuilds only what changed)
sync_package() {
  local folder=$1 file name
  local -A wanted=()
  while read -r file; do
    name=$(basename "$file")
    wanted[$name]=1
    cmp -s "$file" "$folder/$name" || cp "$file" "$folder/$name"
  done < <(package_sources)
  for file in "$folder"/*; do
    [ -e "$file" ] || continue
    [ -n "${wanted[$(basename "$file")]:-}" ] || rm "$file"
  done
}

# the incremental build after a sync; its log is shown only when it fails (a submake of this
# project's build: not its jobserver, LAMMPS's own parallel build)
update_package_build() {
  local log="$build/package-update.log"
  if ! env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL cmake --build "$build" -j "$(nproc)" > "$log" 2>&1; then
    tail -n 40 "$log" >&2
    echo "build-lammps: updating $build with the package failed (log: $log)" >&2
    exit 1
  fi
  grep -q "Building CXX" "$log" && echo "build-lammps: rebuilt $build with the changed package sources" >&2
  return 0
}

if [ -n "$package_src" ]; then
  package_src=$(cd "$package_src" && pwd)
  [ -n "$(package_sources)" ] || { echo "build-lammps: no style sources in $package_src" >&2; exit 1; }
  plain=$(realpath "$src")
  src="$cache/src/$(basename "$plain")-PYROCRACK-$(echo "$plain" | sha256sum | cut -c1-8)"
  mkdir -p "$cache/src"
  make_package_tree "$plain" "$src"
  link_package_libraries "$src"
  options+=(-D PKG_PYROCRACK=on)
fi

version=$(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$src/src/version.h" | tr -d ' ')
key=$( (printf '%s\n' "${options[@]}"; realpath "$src"; c++ --version | head -n1) | sha256sum | cut -c1-12)
build="$cache/lammps-$version-$key"
mkdir -p "$build"
exec 9> "$build.lock"
flock 9    # one build at a time per build folder (two checkouts may share the cache)

if [ -n "$package_src" ]; then sync_package "$src/src/PYROCRACK"; fi
if [ -x "$build/lmp" ] && [ -f "$build/liblammps.so" ] && [ -f "$build/.complete" ]; then
  if [ -n "$package_src" ]; then update_package_build; fi
  echo "$build"
  exit 0
fi

launcher=()
command -v ccache >/dev/null && launcher=(-D CMAKE_CXX_COMPILER_LAUNCHER=ccache -D CMAKE_C_COMPILER_LAUNCHER=ccache)
echo "build-lammps: building LAMMPS $version in $build (takes minutes; done once)" >&2
cmake -S "$src/cmake" -B "$build" "${options[@]}" "${launcher[@]}" >&2
cmake --build "$build" -j "$(nproc)" >&2
printf '%s\n' "$src" > "$build/.source-dir"
touch "$build/.complete"
echo "$build"
