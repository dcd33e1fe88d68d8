#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Python package's build tools, nanobind and scikit-build-core, from Debian's
# archive without PyPI (scripts/install-deps.sh runs it). Debian 12 packages neither: these
# come from bookworm-backports (scikit-build-core and the packaging it needs) and from
# Debian 13 (nanobind: architecture-independent headers, sources and CMake files). apt fetches
# them through a private source list, so the machine's own sources stay as they are; their
# other dependencies come from Debian 12. Idempotent. Run as root (or with sudo available).
set -euo pipefail
# package, the suite it comes from, the least version the build takes
WANT=("nanobind-dev trixie 2.5" "python3-nanobind trixie 2.5"
  "robin-map-dev trixie 1.3" # nanobind takes robin-map >= 1.3; Debian 12 has 1.2
  "python3-scikit-build-core bookworm-backports 0.10"
  "python3-packaging bookworm-backports 25") # scikit-build-core's own floor
missing=()
for want in "${WANT[@]}"; do
  read -r name suite least <<< "$want"
  have=$(dpkg-query -W -f='${Status} ${Version}' "$name" 2>/dev/null || true)
  if [[ "$have" != "install ok installed "* ]] ||
    dpkg --compare-versions "${have##* }" lt "$least"; then
    missing+=("$name/$suite")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-python-build-deps: nanobind and scikit-build-core present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/lists/partial" "$work/cache/archives/partial" "$work/debs"
keyring=/usr/share/keyrings/debian-archive-keyring.gpg
cat > "$work/sources.list" <<SOURCES
deb [signed-by=$keyring] http://deb.debian.org/debian bookworm-backports main
deb [signed-by=$keyring] http://deb.debian.org/debian trixie main
SOURCES
apt_private=(-o Dir::Etc::SourceList="$work/sources.list" -o Dir::Etc::SourceParts=/dev/null
  -o Dir::State::Lists="$work/lists" -o Dir::Cache="$work/cache" -o APT::Sandbox::User=root)
echo "install-python-build-deps: fetching ${missing[*]}"
apt-get "${apt_private[@]}" update -qq
(cd "$work/debs" && apt-get "${apt_private[@]}" download "${missing[@]}")
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
  "$work"/debs/*.deb
