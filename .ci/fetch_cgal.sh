#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Unpacks Debian's libcgal-dev of another suite (CGAL is header-only) into a
# folder, without installing it and without touching the system's apt state,
# and prints the CGAL_DIR to configure with:
#   bash .ci/fetch_cgal.sh SUITE [DEST]         SUITE: trixie (6.0.1), sid (6.2.x)
#   cmake -S . -B build-trixie -DCGAL_DIR="$(bash .ci/fetch_cgal.sh trixie)"
# DEST defaults to build-cgal/SUITE; a DEST already unpacked is reused.
set -euo pipefail
cd "$(dirname "$0")/.."
suite="${1:?usage: fetch_cgal.sh SUITE [DEST]}"
dest="$(mkdir -p "${2:-build-cgal/$suite}" && cd "${2:-build-cgal/$suite}" && pwd)"
cgal_dir="$dest/prefix/usr/lib/x86_64-linux-gnu/cmake/CGAL"
if [ -f "$cgal_dir/CGALConfig.cmake" ]; then
  echo "$cgal_dir"
  exit 0
fi

# The archive address is this machine's own, from its deb822 sources.
uri="$(awk '/^URIs:/ { print $2; exit }' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)"
[ -n "$uri" ] || uri="$(awk '/^deb / && $0 !~ /security/ { print $2; exit }' /etc/apt/sources.list 2>/dev/null || true)"
[ -n "$uri" ] || { echo "fetch_cgal.sh: no Debian archive address in /etc/apt" >&2; exit 1; }

apt_dir="$dest/apt"
mkdir -p "$apt_dir/state/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/sources"
cat > "$apt_dir/sources/alt.sources" <<EOF
Types: deb
URIs: $uri
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
apt_opts=(-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$apt_dir/sources"
          -o Dir::State="$apt_dir/state" -o Dir::Cache="$apt_dir/cache" -o Debug::NoLocking=1
          -o APT::Sandbox::User=root)
apt-get "${apt_opts[@]}" -qq update >&2
(cd "$apt_dir" && apt-get "${apt_opts[@]}" -qq download libcgal-dev >&2)
deb="$(ls "$apt_dir"/libcgal-dev_*.deb)"
dpkg-deb -x "$deb" "$dest/prefix"
rm -rf "$apt_dir"
[ -f "$cgal_dir/CGALConfig.cmake" ] || { echo "fetch_cgal.sh: no CGALConfig.cmake in $deb" >&2; exit 1; }
echo "fetch_cgal.sh: $(basename "$deb") unpacked into $dest/prefix" >&2
echo "$cgal_dir"
